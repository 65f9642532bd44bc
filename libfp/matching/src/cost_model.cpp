#include "fp/matching/cost_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "fp/common/error.h"

namespace fp {

const OptionTable<CostOptions>& CostOptions::Table() {
  using O = CostOptions;
  static const OptionTable<O> table{{
      RealKey("occlusion_cost", &O::occlusion_cost, AtLeast(0)),
      RealKey("hue_step_cost", &O::hue_step_cost, AtLeast(0)),
      RealKey("hue_max_cost", &O::hue_max_cost, AtLeast(0)),
      RealKey("virtual_partial_cost", &O::virtual_partial_cost, AtLeast(0)),
      RealKey("segment_end_cost", &O::segment_end_cost, AtLeast(0)),
      RealKey("same_modality_cost", &O::same_modality_cost, AtLeast(0)),
      RealKey("cross_modality_cost", &O::cross_modality_cost, AtLeast(0)),
      RealKey("appearance_cost", &O::appearance_cost, AtLeast(0)),
      RealKey("appearance_scale", &O::appearance_scale, Above(0)),
      RealKey("lower_ring_weight", &O::lower_ring_weight, AtLeast(0)),
      RealKey("ringed_occlusion_cost", &O::ringed_occlusion_cost, AtLeast(0)),
      RealKey("colour_weight", &O::colour_weight, Interval('[', 0, 1, ']')),
      // Far below 1e-3 the belief is one node's whatever the costs (and a subnormal τ overflows
      // −cost/τ to −inf: a NaN belief); far above 1e3 it is the prior's whatever they are.
      RealKey("probability_temperature", &O::probability_temperature, Interval('[', 1e-3, 1e3, ']'),
              "the belief means nothing beyond"),
      RealKey("min_energy_occlusion", &O::min_energy_occlusion, AtLeast(0)),
      RealKey("min_energy_mismatch", &O::min_energy_mismatch, AtLeast(0)),
      RealKey("min_energy_displacement_weight", &O::min_energy_displacement_weight, AtLeast(0)),
  }};
  return table;
}

void CostOptions::Validate() const {
  Table().Validate(*this);
}

CostModel::CostModel(const CostOptions& o)
    : occlusion_(o.occlusion_cost),
      appearance_cost_(o.appearance_cost),
      appearance_scale_(o.appearance_scale) {
  o.Validate();
  for (int i = 0; i < kSymbolCount; ++i) {
    for (int j = 0; j < kSymbolCount; ++j) {
      const char a = SymbolAt(i);
      const char b = SymbolAt(j);
      double cost;
      const auto ha = HueBin(a);
      const auto hb = HueBin(b);
      const FeatureType ta = TypeOf(a);
      const FeatureType tb = TypeOf(b);
      const auto is = [&](FeatureType x, FeatureType y) {
        return (ta == x && tb == y) || (ta == y && tb == x);
      };
      if (a == b) {
        cost = 0.0;
      } else if (ha && hb) {
        const int d = std::abs(*ha - *hb);
        const int circular = std::min(d, kHueBins - d);
        cost = std::min(circular * o.hue_step_cost, o.hue_max_cost);
      } else if (is(FeatureType::kVirtual, FeatureType::kCorner) ||
                 is(FeatureType::kVirtual, FeatureType::kVerticalEdge)) {
        cost = o.virtual_partial_cost;
      } else if (is(FeatureType::kCorner, FeatureType::kSegmentEnd)) {
        cost = o.segment_end_cost;
      } else if (ModalityOf(a) == ModalityOf(b)) {
        cost = o.same_modality_cost;
      } else {
        cost = o.cross_modality_cost;
      }
      table_[i][j] = cost;
    }
  }
}

CostModel::CostModel(double mismatch, double occlusion) : occlusion_(occlusion) {
  for (int i = 0; i < kSymbolCount; ++i) {
    for (int j = 0; j < kSymbolCount; ++j) table_[i][j] = (i == j) ? 0.0 : mismatch;
  }
}

double CostModel::FeatureSubstitution(const Feature& a, const Feature& b) const {
  const double symbols = Substitution(a.symbol, b.symbol);
  if (appearance_cost_ <= 0.0 || a.symbol != b.symbol) return symbols;
  const std::optional<double> d = AppearanceDistance(a.appearance, b.appearance);
  if (!d) return symbols;
  return symbols + appearance_cost_ * std::min(1.0, *d / appearance_scale_);
}

CostModel CostModel::Uniform(double mismatch, double occlusion) {
  if (!(mismatch >= 0.0 && occlusion >= 0.0)) throw Error("CostModel::Uniform: negative cost");
  return CostModel(mismatch, occlusion);
}

}  // namespace fp
