// A whole calibration run, as fp-calibrate does it (so that a test can drive it): experience — a
// rawlog with revisits (fingerprints extracted at its places, [extract]; poses from the truth,
// else the scan-matched odometry) or a time-ordered fingerprint file — to the fits of paper §3
// and beyond: the uncertainty bounds by the likelihood of re-observation (calibration.h), the
// bounds, costs and τ by recognition of the revisits (discriminative_fit.h), kept only when they
// recognise more held-out revisits than the base (MostRecognising), and the new-place likelihood
// (new_place_fit.h); then the base config with the kept keys replaced (comments kept).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fp/calibration/calibration.h"
#include "fp/report/calibration_report.h"

namespace fp {

/// What fp-calibrate is told (its options, each described in its --help).
struct CalibrationRunOptions {
  std::string experience;   ///< a rawlog, or time-ordered fingerprints (.fp)
  std::string truth;        ///< rawlog only: its ground truth (passes by true pose)
  std::string base_config;  ///< empty: the commented defaults (apps/topo-slam/topo-slam.ini)
  bool fit_min_max = false;
  /// "label" or "pose"; empty: pose for a rawlog, label for a .fp file.
  std::string associate;
  double radius = 0.5;  ///< same-place radius of the association by pose (m)
  int min_frames_apart = 10;
  std::string fit = "both";   ///< "likelihood", "recognition" or "both"
  double place_radius = 2.0;  ///< places without labels, and of the new-place fit (m)
  int iterations = 25;        ///< recognition fit: solver iterations at most
  double hold_out = 0.25;     ///< share of the revisits, the last ones in time, in [0, 0.9]
  /// Recognition fit: the heading known to within ± this (degrees); unset: all rotations.
  std::optional<double> heading_window_deg;
};

struct CalibrationRunResult {
  std::string config;  ///< the calibrated INI file's content
  std::string text;    ///< the report for people (stdout)
  std::string json;    ///< the report as JSON (calibration_report.h)
  /// For the plot (RenderCalibrationPng, calibration_report.h): the likelihood fit per type and
  /// every re-observation sample.
  std::vector<TypeCalibration> per_type;
  std::vector<ReobservationSample> samples;
  /// For the plot too: the recognition fit's bounds and those the config holds.
  CalibrationPlotFits fits;
};

/// Throws fp::Error naming the option for a value that is out of range or unknown, before any
/// work.
void CheckCalibrationRunOptions(const CalibrationRunOptions& options);

/// The run. `log` receives the progress lines ("N fingerprints, M re-observation samples", what
/// was kept). Throws fp::Error naming the input for unreadable experience or experience without a
/// revisit.
CalibrationRunResult RunCalibration(const CalibrationRunOptions& options,
                                    const std::function<void(const std::string&)>& log);

}  // namespace fp
