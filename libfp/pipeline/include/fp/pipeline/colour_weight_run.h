// The run behind fp-calibrate --images (so that a test can drive it): labelled 360° photos — a
// CSV list as fp-extract --images reads it — to the colour weight of the recommended recogniser
// (evaluation/recommended_recogniser.h), fitted with each photo held out in turn
// (calibration/colour_weight_fit.h) and written as [matching] colour_weight into the base config
// (comments kept). The photos are extracted as fp-extract --images extracts them (the photos'
// profile under the base's keys), so the weight is fitted on the fingerprints fp-eval and fp-match
// will be given. The same from fingerprints already extracted, with their descriptors
// (fp-calibrate -i LABELLED.fp --descriptors D.desc: e.g. a robot camera's places with their truth
// rooms).
#pragma once

#include <functional>
#include <string>

#include "fp/calibration/colour_weight_fit.h"

namespace fp {

/// Either `images`, or `fingerprints` and `descriptors`.
struct ColourWeightRunOptions {
  std::string images;        ///< the CSV list of labelled photos
  std::string fingerprints;  ///< labelled fingerprints (.fp)
  std::string descriptors;   ///< their descriptors (.desc, fp-extract --descriptors)
  /// Empty: the photos' profile (apps/fp-extract/photos.ini) for `images`, the commented defaults
  /// (apps/topo-slam/topo-slam.ini) for `fingerprints`.
  std::string base_config;
};

struct ColourWeightRunResult {
  std::string config;  ///< the calibrated INI file's content
  std::string text;    ///< the report for people (stdout)
  std::string json;    ///< the report as JSON (apps/fp-calibrate/README.md)
  ColourWeightFit fit;
};

/// The run. `log` receives progress lines. Throws fp::Error naming the file (or its line) for an
/// unreadable list, photo, fingerprint or descriptor file, a fingerprint without a colour
/// histogram, and for input none of whose places (labels) has two entries.
ColourWeightRunResult RunColourWeightCalibration(
    const ColourWeightRunOptions& options, const std::function<void(const std::string&)>& log);

}  // namespace fp
