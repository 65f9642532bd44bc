// The costs of fingerprint matching (paper §4): what it costs to align two features and to
// skip one (an occlusion). The paper fixes these "experimentally in function of the
// similarity between characters"; our defaults follow docs/design.md "Matching":
//   same symbol                               0
//   two hues, circular bin distance d (0..8)  min(d * hue_step_cost, hue_max_cost)
//   'f' and 'c', or 'f' and 'v'               virtual_partial_cost  ('f' is partly both)
//   'c' and 'e' (both segment extremities)    segment_end_cost
//   other pairs of one modality (v–hue, c–b)  same_modality_cost
//   across modalities, and 'n' vs a feature   cross_modality_cost
//   skipping a feature (occlusion)            occlusion_cost
// With uncertainty (§4.1) every cost involving a feature is weighted by how sure we are of it:
//   align(a, b) = cost(a, b) * (u_a + u_b) / 2,   skip(a) = occlusion_cost * u_a,
// so an uncertain map feature that is not seen costs little.
// Appearance: two features of one symbol that both carry an appearance (feature.h; camera
// features) and look different are not the same feature seen again, so their cost(a, b) gains
//   appearance_cost * min(1, AppearanceDistance(a, b) / appearance_scale),
// only ever added (an appearance never makes a pair cheaper than its symbols), so that the
// order constraint of the alignment becomes the geometric verification of appearance matches.
#pragma once

#include <array>

#include "fp/common/option_table.h"
#include "fp/model/feature.h"

namespace fp {

/// INI section [matching] (shared by the three matchers and the cost → probability mapping).
struct CostOptions : public TableOptions<CostOptions> {
  static constexpr const char* kSection = "matching";
  double occlusion_cost = 0.6;
  double hue_step_cost = 0.1;
  double hue_max_cost = 0.8;
  double virtual_partial_cost = 0.3;
  double segment_end_cost = 0.3;
  double same_modality_cost = 0.8;
  double cross_modality_cost = 1.0;
  /// Added to the cost of two features of one symbol whose appearances differ by
  /// appearance_scale or more (linear below); 0 switches appearance off.
  double appearance_cost = 0.5;
  /// The appearance distance (feature.h) at which two features of one symbol count as
  /// different; camera edges' profiles have unit length, so their distance is in [0, 2].
  double appearance_scale = 1.5;
  /// Ring 1's cost (the camera's lower band, feature.h; and that of each further band layer's lower
  /// band, rings 3, 5, ...) counts this much beside ring 0's in a pair's cost (ring_matcher.h).
  /// 0.5: the lower band adds to the wall band but tells rooms apart less well on its own, so it
  /// counts for less (docs/results.md "Matching costs"; docs/design.md "The lower band"). No effect
  /// on fingerprints without a lower band.
  double lower_ring_weight = 0.5;
  /// occlusion_cost for the rings of a band layer in whose lower band either fingerprint has a
  /// feature (ring_matcher.h). Only the photos' profile makes one (topo-slam refuses it), and
  /// between two real photos of one room a feature is seen again far less often than on a robot's
  /// sensors (lighting and parallax make edges appear and vanish), so skipping one must cost less:
  /// 0.4, against occlusion_cost's 0.6 (docs/results.md "Matching costs";
  /// docs/design.md "The lower band"). No effect on fingerprints without a lower band.
  double ringed_occlusion_cost = 0.4;
  /// The colour histogram's weight in the recommended recogniser (fp-eval's row
  /// global_alignment_uncertainty_colour, fp-match's ranking with --descriptors): the alignment
  /// with uncertainty's costs and the colour histogram's χ², each divided by its median over the
  /// references, mixed as (1 − colour_weight) · alignment + colour_weight · colour (FusedRanker,
  /// evaluation/rankers.h), in [0, 1]; 0 is the fingerprint alone. Not a cost of the alignment
  /// itself: the matchers and topo-slam do not read it. fp-calibrate --images fits it on labelled
  /// photos; 0.3, unfitted, is what Table 1's simulated offices chose (docs/design.md "Fused with
  /// colour").
  double colour_weight = 0.3;
  /// τ of the likelihood exp(-cost / τ) (see MatchLikelihood in matcher.h). 1 rather than 2: the
  /// likelihood of a revisit (cost ≈ 1) against a neighbour (cost ≈ 6) must outweigh the motion
  /// model's preference for the neighbour, and τ = 2 flattens it too much
  /// (docs/results.md "Localization"). To be fitted from labelled data.
  double probability_temperature = 1.0;
  /// Minimum energy baseline: energy of an occluded feature, of a symbol mismatch, and the
  /// weight of the angular displacement term (energy per π radians of displacement).
  double min_energy_occlusion = 0.6;
  double min_energy_mismatch = 1.0;
  double min_energy_displacement_weight = 1.0;

  /// Throws fp::Error naming the key of the first invalid (negative or non-finite) value.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<CostOptions>& Table();
};

/// The symbol-pair cost table built from CostOptions; immutable, cheap to copy (4 KiB).
class CostModel {
 public:
  explicit CostModel(const CostOptions& options = CostOptions());

  /// The paper's Figure 2 cost function: 0 for equal symbols, `mismatch` otherwise, and
  /// `occlusion` to skip a symbol.
  static CostModel Uniform(double mismatch, double occlusion);

  /// Cost of aligning symbol a with symbol b (symmetric). Preconditions: valid symbols.
  double Substitution(char a, char b) const { return table_[SymbolIndex(a)][SymbolIndex(b)]; }
  double SubstitutionByIndex(int a, int b) const { return table_[a][b]; }
  /// Cost of skipping one feature.
  double Occlusion() const { return occlusion_; }

  /// Cost of aligning feature a with feature b: their symbols' cost plus, for one symbol and
  /// two appearances, the appearance term (file comment). Exactly Substitution(a.symbol,
  /// b.symbol) when either has no appearance or appearance_cost is 0.
  double FeatureSubstitution(const Feature& a, const Feature& b) const;
  /// True when FeatureSubstitution may differ from the symbols' cost (appearance_cost > 0).
  bool uses_appearance() const { return appearance_cost_ > 0.0; }

  /// With uncertainty (§4.1): cost(a, b) * (u_a + u_b) / 2, cost = FeatureSubstitution.
  double SubstitutionWithUncertainty(const Feature& a, const Feature& b) const {
    return FeatureSubstitution(a, b) * 0.5 * (a.u + b.u);
  }
  /// With uncertainty (§4.1): occlusion * u.
  double OcclusionWithUncertainty(const Feature& a) const { return occlusion_ * a.u; }

 private:
  CostModel(double mismatch, double occlusion);
  std::array<std::array<double, kSymbolCount>, kSymbolCount> table_{};
  double occlusion_ = 0.6;
  double appearance_cost_ = 0.0;
  double appearance_scale_ = 1.0;
};

}  // namespace fp
