// Which frames of a rawlog are places, and what the robot has at each: the one rule that
// fp-extract, fp-calibrate and topo-slam share, so that the fingerprints one tool writes are
// the ones another sees. The rule is [extract] place_mode (extract_options.h):
//   - "frame": every sensory frame;
//   - "distance": the first frame, then every place_distance_m metres of odometry;
//   - "events": topo-slam's place events ([events], events/place_event_trigger.h): a travel
//     distance, or a change of the place type the lasers see (told from a view all around: a
//     part view's type changes with the heading), or (optionally) a dissimilar fingerprint.
// topo-slam always uses "events". The place description (place type, doors; place_topology.h)
// is computed for every frame in "events" mode (the rule needs it) and, in the others, for the
// places of a caller that asks for it; the fingerprint only for the places, unless the
// dissimilarity test needs it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fp/events/place_event_detector.h"
#include "fp/events/place_event_trigger.h"
#include "fp/matching/cost_model.h"
#include "fp/model/fingerprint.h"
#include "fp/model/place.h"
#include "fp/sensors/laser_features.h"
#include "fp/sensors/place_extractor.h"
#include "fp/sensors/place_topology.h"
#include "fp/sensors/rawlog_io.h"

namespace fp {

/// What PlaceEventSource takes: the extraction, the place type rule and topo-slam's event rule
/// with the costs of its dissimilarity test.
struct PlaceEventSourceOptions {
  PlaceExtractorOptions extraction;
  PlaceTopologyOptions topology;  ///< [topology]
  PlaceEventOptions events;       ///< [events]
  CostOptions matching;           ///< [matching]
};

class PlaceEventSource {
 public:
  /// `mode` overrides options.extraction.extract.place_mode when given (topo-slam: kEvents).
  explicit PlaceEventSource(const PlaceEventSourceOptions& options,
                            std::optional<PlaceMode> mode = std::nullopt);

  /// True when `frame` (fed in rawlog order) is a place; then `fingerprint` and, when given,
  /// `place` are set. `source` names the rawlog in error messages.
  bool Consider(const SensorFrame& frame, const std::string& source, Fingerprint& fingerprint,
                PlaceDescription* place = nullptr);

  PlaceMode mode() const { return mode_; }
  /// The last frame considered was seen by lasers that do not cover the circle: its place type
  /// was told from a part view (place_topology.h).
  bool part_view() const { return part_view_; }
  /// Seconds spent describing places (place type) and extracting fingerprints.
  double topology_seconds() const { return topology_seconds_; }
  double extract_seconds() const { return extract_seconds_; }

 private:
  // The place type from the merged scans (kept in merged_ for Extract: one merge per frame).
  PlaceDescription Describe(const SensorFrame& frame);
  Fingerprint Extract(const SensorFrame& frame, const std::string& source, bool merged);

  PlaceEventSourceOptions options_;
  PlaceMode mode_;
  PlaceExtractor extractor_;
  PlaceEventDetector detector_;  // frame and distance modes
  PlaceEventTrigger trigger_;    // events mode
  std::vector<LaserPoint> merged_;
  bool part_view_ = false;  // the last frame's lasers did not see all around
  double topology_seconds_ = 0.0;
  double extract_seconds_ = 0.0;
};

}  // namespace fp
