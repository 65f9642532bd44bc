// Whether a topo-slam run recognised the places it came back to, measured on its trace against
// the ground truth (docs/outputs.md, report.json). Events are compared only with events at least
// `lag_events` earlier, so that standing still or creeping along is not counted as a revisit.
//  - A node's held events at event i: the events j <= i - lag whose best node is i's.
//  - True revisit: event i lies within `revisit_radius` of some event j <= i - lag.
//  - Recognised: a true revisit that made no new node, whose best node holds an event within
//    `node_radius` of event i. recall = recognised / true revisits.
//  - A true revisit not recognised either made a new node, or merged into a node that only the
//    last lag − 1 events hold, one of them within `node_radius` (the robot turned round in a
//    dead end and took the node it made on the way in: the right place, but no loop closed),
//    or neither (a false merge, or a recent node far off).
//  - Merge: an event that made no new node, whose best node holds an event. False merge: a
//    merge whose held events all lie farther than `node_radius`. false merge rate = false
//    merges / merges.
//  - Distinct places: leader clustering of the true positions in event order (an event leads a
//    new place when no earlier leader lies within `revisit_radius`). nodes per place = events
//    that made a new node / distinct places.
// Events without a truth are left out of every figure, as event i and as event j. "Within"
// means at a distance <= the radius. Event indices are EventOutcome::event.
#pragma once

#include <optional>
#include <vector>

#include "fp/slam/topo_slam.h"

namespace fp {

struct LoopClosureOptions {
  int lag_events = 5;           ///< L: a revisit is of an event at least this many events back
  double revisit_radius = 1.5;  ///< metres: the same true place
  double node_radius = 3.0;     ///< metres: a node's held event is where the robot is
};

struct LoopClosureEvaluation {
  LoopClosureOptions options;
  int true_revisits = 0;
  int recognised = 0;
  std::optional<double> recall;     ///< absent without true revisits
  int missed_as_new_node = 0;       ///< true revisits that made a new node
  int missed_into_recent_node = 0;  ///< ... merged into a near node held only by recent events
  int merges = 0;
  int false_merges = 0;
  std::optional<double> false_merge_rate;  ///< absent without merges
  int new_nodes = 0;                       ///< events with a truth that made a new node
  int distinct_places = 0;
  std::optional<double> nodes_per_place;  ///< absent without places
};

/// The figures above over `trace` (all events of a run).
LoopClosureEvaluation EvaluateLoopClosures(const std::vector<EventOutcome>& trace,
                                           const LoopClosureOptions& options = {});

}  // namespace fp
