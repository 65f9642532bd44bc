// A fingerprint (paper §2): the circular list of the features around one place, in angular
// order, with the place's metadata. The list is circular: the first feature follows the last,
// and matching considers every cyclic rotation because the robot's heading is unknown.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fp/common/pose.h"
#include "fp/model/feature.h"

namespace fp {

struct Fingerprint {
  /// Identifier of this fingerprint (unique within a file by convention, not enforced).
  std::string id;
  /// Place label, e.g. the room; empty when unknown. Whitespace is not allowed (codec).
  std::string label;
  /// Where the fingerprint was taken, when known.
  std::optional<Pose2D> pose;
  /// Features in increasing bearing order (the builder guarantees it; the codec keeps order).
  std::vector<Feature> features;

  std::size_t size() const { return features.size(); }
  bool empty() const { return features.empty(); }

  /// The symbol string, e.g. "cbccbnfGenEnv...".
  std::string symbols() const;

  friend bool operator==(const Fingerprint& a, const Fingerprint& b) {
    return a.id == b.id && a.label == b.label && a.pose == b.pose && a.features == b.features;
  }
};

/// True when a feature of `f` is in a ring other than 0 (Feature::ring: the camera's lower
/// band, its further band layers); such a fingerprint is several circular strings
/// (fp/matching/ring_matcher.h).
bool HasRings(const Fingerprint& f);

/// A fingerprint whose features are the `symbols` at evenly spaced bearings, all with
/// uncertainty `u` and value 0. Handy for tests and for the paper's string examples.
Fingerprint FingerprintFromSymbols(const std::string& symbols, double u = 1.0);

}  // namespace fp
