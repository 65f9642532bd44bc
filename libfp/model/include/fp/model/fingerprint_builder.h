// Fingerprint generation (paper §2.2, Figure 1): the features of every sensor, each with its
// bearing and u, become one circular list in angular order. Two steps follow the merge:
//  1. a corner 'c' and a vertical edge 'v' closer in bearing than `fusion_tolerance_deg`
//     become one virtual feature 'f' (bearing: their circular mean; u: the mean of both, §3;
//     value: the corner's distance). Pairs are fused closest first, each feature at most once.
//  2. between two consecutive features (circularly, across 0°) with an angular gap g, the
//     builder inserts floor(g / empty_space_step_deg) empty-space features 'n', spread evenly
//     inside the gap; each gets u = UncertaintyModel::Empty(g) and value g (radians).
//     Only the part of a gap that the sensors looked at counts: 'n' says "nothing there", and
//     behind a single front laser nothing was seen, not seen empty. By default (no field of
//     view given) the whole circle was observed.
// A fingerprint may have two rings (Feature::ring: 1 for the camera's lower band): each ring is
// built apart by the two steps above (its own gaps and `n`, a corner fuses only within ring 0)
// and the rings' features are then merged in bearing order, each keeping its ring.
#pragma once

#include <cmath>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/model/fingerprint.h"
#include "fp/model/uncertainty.h"

namespace fp {

/// The smallest empty-space step (degrees): a smaller one fills a gap with more 'n' features than
/// any sensor resolves (1e-6 would make 360 million) and no matcher could align them.
inline constexpr double kMinEmptySpaceStepDeg = 1.0;

/// INI section [fingerprint].
struct FingerprintBuilderOptions : public TableOptions<FingerprintBuilderOptions> {
  static constexpr const char* kSection = "fingerprint";
  /// Largest bearing difference (degrees) at which a corner and an edge are one 'f'.
  double fusion_tolerance_deg = 2.0;
  /// Angle (degrees) that one 'n' stands for (the paper's 20°).
  /// In [kMinEmptySpaceStepDeg, 360]: at most 360 'n' features in a fingerprint.
  double empty_space_step_deg = 20.0;

  /// Throws fp::Error naming the key of an invalid value.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<FingerprintBuilderOptions>& Table();
};

class FingerprintBuilder {
 public:
  FingerprintBuilder(FingerprintBuilderOptions options, UncertaintyModel model);

  /// One fingerprint from features of any sensors in any order. Input features must carry
  /// their u (the extractors compute it); bearings are wrapped into [0, 2π). Input 'f' and 'n'
  /// features are rejected (fp::Error): the builder makes those. No features → an empty
  /// fingerprint (nothing to anchor empty space to).
  Fingerprint Build(const std::vector<Feature>& features) const;

  /// An angular interval [from, from + width) of bearings (radians) that a sensor observed.
  struct Arc {
    double from = 0.0;
    double width = 2.0 * M_PI;
  };
  /// The same with the observed field of view: empty space is only inserted inside `observed`
  /// (a union of arcs; empty = nothing observed besides the features themselves).
  Fingerprint Build(const std::vector<Feature>& features, const std::vector<Arc>& observed) const;

  const FingerprintBuilderOptions& options() const { return options_; }
  const UncertaintyModel& model() const { return model_; }

 private:
  FingerprintBuilderOptions options_;
  UncertaintyModel model_;
};

}  // namespace fp
