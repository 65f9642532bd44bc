#include "fp/matching/cost_model.h"

#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "fp/common/error.h"
#include "fp/common/ini_value.h"

namespace fp {

void CostOptions::Validate() const {
  const std::pair<const char*, double> values[] = {
      {"occlusion_cost", occlusion_cost},
      {"hue_step_cost", hue_step_cost},
      {"hue_max_cost", hue_max_cost},
      {"virtual_partial_cost", virtual_partial_cost},
      {"segment_end_cost", segment_end_cost},
      {"same_modality_cost", same_modality_cost},
      {"cross_modality_cost", cross_modality_cost},
      {"min_energy_occlusion", min_energy_occlusion},
      {"min_energy_mismatch", min_energy_mismatch},
      {"min_energy_displacement_weight", min_energy_displacement_weight},
  };
  for (const auto& [key, v] : values) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      throw Error(std::string("[matching] ") + key + "=" + std::to_string(v) +
                  ": must be finite and >= 0");
    }
  }
  if (!(std::isfinite(probability_temperature) && probability_temperature > 0.0)) {
    throw Error("[matching] probability_temperature=" + std::to_string(probability_temperature) +
                ": must be > 0");
  }
}

void CostOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) {
  occlusion_cost = c.read_double(s, "occlusion_cost", occlusion_cost);
  hue_step_cost = c.read_double(s, "hue_step_cost", hue_step_cost);
  hue_max_cost = c.read_double(s, "hue_max_cost", hue_max_cost);
  virtual_partial_cost = c.read_double(s, "virtual_partial_cost", virtual_partial_cost);
  segment_end_cost = c.read_double(s, "segment_end_cost", segment_end_cost);
  same_modality_cost = c.read_double(s, "same_modality_cost", same_modality_cost);
  cross_modality_cost = c.read_double(s, "cross_modality_cost", cross_modality_cost);
  probability_temperature = c.read_double(s, "probability_temperature", probability_temperature);
  min_energy_occlusion = c.read_double(s, "min_energy_occlusion", min_energy_occlusion);
  min_energy_mismatch = c.read_double(s, "min_energy_mismatch", min_energy_mismatch);
  min_energy_displacement_weight =
      c.read_double(s, "min_energy_displacement_weight", min_energy_displacement_weight);
  Validate();
}

void CostOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const {
  WriteExactDouble(c, s, "occlusion_cost", occlusion_cost);
  WriteExactDouble(c, s, "hue_step_cost", hue_step_cost);
  WriteExactDouble(c, s, "hue_max_cost", hue_max_cost);
  WriteExactDouble(c, s, "virtual_partial_cost", virtual_partial_cost);
  WriteExactDouble(c, s, "segment_end_cost", segment_end_cost);
  WriteExactDouble(c, s, "same_modality_cost", same_modality_cost);
  WriteExactDouble(c, s, "cross_modality_cost", cross_modality_cost);
  WriteExactDouble(c, s, "probability_temperature", probability_temperature);
  WriteExactDouble(c, s, "min_energy_occlusion", min_energy_occlusion);
  WriteExactDouble(c, s, "min_energy_mismatch", min_energy_mismatch);
  WriteExactDouble(c, s, "min_energy_displacement_weight", min_energy_displacement_weight);
}

CostModel::CostModel(const CostOptions& o) : occlusion_(o.occlusion_cost) {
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

CostModel CostModel::Uniform(double mismatch, double occlusion) {
  if (!(mismatch >= 0.0 && occlusion >= 0.0)) throw Error("CostModel::Uniform: negative cost");
  return CostModel(mismatch, occlusion);
}

}  // namespace fp
