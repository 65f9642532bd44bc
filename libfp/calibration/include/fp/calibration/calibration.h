// Fitting the uncertainty bounds of paper §3 from experience, with Ceres. The paper sets
// low_bound / high_bound "experimentally"; here u is what it is defined to be — the
// probability that a perceived feature is there again at the next pass — and the bounds of a
// feature type maximise the Bernoulli likelihood of the recorded outcomes:
//   L = Π_i u(v_i)^{y_i} (1 − u(v_i))^{1 − y_i},   y_i = 1 when feature i was re-observed.
// The piecewise-linear u(v) has hinges where the gradient vanishes; for the solver the clamp is
// smoothed, clamp01(t) ≈ [softplus(k t) − softplus(k (t − 1))] / k, with k raised over three
// solves (4, 16, 64) so that the final fit is that of the hinged model; likelihoods reported
// are of the exact, hinged model. Constraints by construction: the ramp lies inside the range
// of values the experience covers, [lo, hi] (a bound outside it is not supported by any sample,
// and the likelihood alone drives low bounds far out of it: docs/results.md "Calibration"):
// low = lo + (hi − lo) σ(p0), high = low + (hi − low) σ(p1), so lo < low < high < hi; when
// min/max are fitted, max = σ(b), min = max · σ(a), so 0 <= min < max <= 1. Values are
// standardised (mean 0, standard deviation 1) for the solver and mapped back.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fp/model/feature.h"
#include "fp/model/uncertainty.h"

namespace fp {

/// One perceived feature and whether it was there again at the next pass.
struct ReobservationSample {
  FeatureType type = FeatureType::kCorner;
  double value = 0.0;
  bool reobserved = false;
  /// The position in the sequence of the pass that re-observed it (or not), so that the
  /// experience can be split in time (HoldOut in experience.h).
  std::size_t revisit = 0;
};

/// One row of a reliability table: predicted u in [u_low, u_high), how many samples, and the
/// share of them that were re-observed.
struct ReliabilityBin {
  double u_low = 0.0;
  double u_high = 0.0;
  int samples = 0;
  double observed_rate = 0.0;
  double mean_predicted = 0.0;
};

struct TypeCalibration {
  FeatureType type = FeatureType::kCorner;
  int samples = 0;
  int reobserved = 0;
  bool fitted = false;
  std::string message;     ///< why not fitted, or the solver's summary line
  double value_min = 0.0;  ///< the range of the samples' values (the fitted ramp lies inside)
  double value_max = 0.0;
  UncertaintyBounds before;
  UncertaintyBounds after;
  double log_likelihood_before = 0.0;
  double log_likelihood_after = 0.0;
  std::vector<ReliabilityBin> reliability_before;
  std::vector<ReliabilityBin> reliability_after;
  /// The same likelihoods on the experience kept out of the fit (HoldOut in experience.h).
  int held_out_samples = 0;
  double held_out_log_likelihood_before = 0.0;
  double held_out_log_likelihood_after = 0.0;
};

struct CalibrationOptions {
  bool fit_min_max = false;  ///< also fit min and max (otherwise kept from the base model)
  int min_samples = 20;      ///< fewer samples of a type → its defaults are kept
  int reliability_bins = 5;
};

/// Log-likelihood of `samples` under bounds `b` (hinged model; u clamped to [1e-9, 1 − 1e-9]).
double LogLikelihood(const std::vector<ReobservationSample>& samples, const UncertaintyBounds& b);

/// The reliability table of `samples` under `b`: `bins` equal-width bins of predicted u over
/// [min_u, max_u] (one bin when min_u == max_u).
std::vector<ReliabilityBin> Reliability(const std::vector<ReobservationSample>& samples,
                                        const UncertaintyBounds& b, int bins);

/// Fits one type's bounds from its samples (all of `samples` must be of that type), starting
/// from `base`. Degenerate input (too few samples, all or none re-observed) is not fitted: the
/// result keeps `base` and says why.
TypeCalibration CalibrateType(FeatureType type, const std::vector<ReobservationSample>& samples,
                              const UncertaintyBounds& base, const CalibrationOptions& options);

/// Fits every type with piecewise-linear bounds (edge, hue, corner — segment ends count as
/// corners) and returns the calibrated model (unfitted types keep `base`) with the per-type
/// results.
UncertaintyModel Calibrate(const std::vector<ReobservationSample>& samples,
                           const UncertaintyModel& base, const CalibrationOptions& options,
                           std::vector<TypeCalibration>* per_type);

/// Fills each type's held-out figures: its samples of `held_out` and their log-likelihood
/// under the bounds before and after the fit.
void ScoreHeldOut(const std::vector<ReobservationSample>& held_out,
                  std::vector<TypeCalibration>& per_type);

/// The type whose bounds a sample's feature uses (segment ends use the corners').
inline FeatureType BoundsType(FeatureType t) {
  return t == FeatureType::kSegmentEnd ? FeatureType::kCorner : t;
}

}  // namespace fp
