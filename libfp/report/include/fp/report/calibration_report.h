// fp-calibrate's report: per feature type the number of samples, the log-likelihood before and
// after the fit, the bounds, and the reliability tables (JSON and text), and a PNG of each
// fitted curve u(value) over the binned re-observation rates.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fp/calibration/calibration.h"
#include "fp/calibration/discriminative_fit.h"
#include "fp/calibration/new_place_fit.h"

namespace fp {

/// What the fit was made from, for the report.
struct CalibrationInput {
  std::string experience;   ///< the input file
  std::string truth;        ///< its truth file, empty when none
  std::string association;  ///< "label", "pose (truth)" or "pose (odometry)"
  double same_place_radius = 0.0;
  std::size_t fingerprints = 0;
  double held_out_fraction = 0.0;
  /// The recognition fit's known-heading window (degrees; fp-calibrate --heading-window),
  /// unset over all rotations.
  std::optional<double> heading_window_deg;
  std::string date;  ///< ISO 8601, UTC
};

/// The JSON report: "types" (per type: samples, likelihoods before/after on the fitted and on
/// the held-out part, bounds, the values' range, reliability tables), "input" and
/// "log_likelihood" summed over the types: {"fit": {"before", "after", "samples"},
/// "held_out": {...}}; with `recognition`, also "recognition": the discriminative fit's
/// figures before and after on the fitted and the held-out queries, and its parameters; with
/// `new_place`, also "new_place": new_node_dissimilarity before/after and the new-place fit's
/// figures on the fitted and held-out events (new_place_fit.h); with `candidates`, also
/// "matcher": {"kept": the name of candidates[kept], "candidates": [{"name", "held_out":
/// {"queries", "top1", "mean_log_probability"}}]} (MostRecognising).
std::string FormatCalibrationJson(const std::vector<TypeCalibration>& types,
                                  const CalibrationInput& input = {},
                                  const DiscriminativeResult* recognition = nullptr,
                                  const NewPlaceFit* new_place = nullptr,
                                  const std::vector<RecognitionCandidate>* candidates = nullptr,
                                  std::size_t kept = 0);

/// The discriminative fit in a few lines of text.
std::string FormatRecognitionText(const DiscriminativeResult& recognition);
/// Which parameters the matcher is given and the held-out figures of each candidate.
std::string FormatMatcherChoiceText(const std::vector<RecognitionCandidate>& candidates,
                                    std::size_t kept);
/// The new-place fit in a few lines of text.
std::string FormatNewPlaceText(const NewPlaceFit& new_place);
std::string FormatCalibrationText(const std::vector<TypeCalibration>& types);

/// Beside each type's likelihood fit (TypeCalibration), what fp-calibrate's plot draws: the
/// recognition fit's bounds, when it fitted, and the bounds the calibrated config holds.
struct CalibrationPlotFits {
  std::optional<UncertaintyModel> recognition;
  std::optional<UncertaintyModel> written;
};

/// One curve of a type's panel: the base's ("base"), the likelihood fit's ("likelihood fit", where
/// it fitted) or the recognition fit's ("recognition fit", where it moved the type's bounds);
/// `written` when the calibrated config holds its bounds.
struct PlottedFit {
  std::string name;
  UncertaintyBounds bounds;
  bool written = false;
};
std::vector<PlottedFit> PlottedFits(const TypeCalibration& type, const CalibrationPlotFits& fits);

/// One panel per type: the samples binned by value (observed re-observation rate, dot size
/// by count), the base's curve (grey), the likelihood fit's (blue) and, with `fits`, the
/// recognition fit's (orange); the legend marks the one the config holds "(written)".
/// `samples` holds every type's.
std::string RenderCalibrationPng(const std::vector<TypeCalibration>& types,
                                 const std::vector<ReobservationSample>& samples,
                                 const CalibrationPlotFits& fits = {});

}  // namespace fp
