// The run behind fp-calibrate --images (so that a test can drive it): labelled 360° photos — a
// CSV list as fp-extract --images reads it — to the colour weight of the recommended recogniser
// (evaluation/recommended_recogniser.h), fitted with each photo held out in turn
// (calibration/colour_weight_fit.h) and written as [matching] colour_weight into the base config
// (comments kept). The photos are extracted as fp-extract --images extracts them (the photos'
// profile under the base's keys), so the weight is fitted on the fingerprints fp-eval and fp-match
// will be given.
#pragma once

#include <functional>
#include <string>

#include "fp/calibration/colour_weight_fit.h"

namespace fp {

struct PhotoCalibrationOptions {
  std::string images;       ///< the CSV list of labelled photos
  std::string base_config;  ///< empty: the photos' profile (apps/fp-extract/photos.ini)
};

struct PhotoCalibrationResult {
  std::string config;  ///< the calibrated INI file's content
  std::string text;    ///< the report for people (stdout)
  std::string json;    ///< the report as JSON (README "fp-calibrate")
  ColourWeightFit fit;
};

/// The run. `log` receives progress lines. Throws fp::Error naming the CSV (or its line) for an
/// unreadable list or photo, and for photos none of whose places has two photos.
PhotoCalibrationResult RunPhotoCalibration(const PhotoCalibrationOptions& options,
                                           const std::function<void(const std::string&)>& log);

}  // namespace fp
