// How global localization on a given map did (docs/outputs.md, report.json): a robot that starts
// somewhere, or drives off the map for a while, can only be expected to localize where the map
// is. An event is *on mapped ground* when its true position lies within `radius` of some node's
// position (the mean true position of the node's places). Convergence is counted from the first
// event on mapped ground: the 1-based number of events from it to the first event that is sure
// (H < α) and correctly localized (its believed node within `radius`); the accuracy after is
// over the events on mapped ground from that one on. In a mapping run every event is on mapped
// ground (it made or merged into a node), so these figures are meant for --map-in runs.
#pragma once

#include <optional>
#include <vector>

#include "fp/slam/topo_map.h"
#include "fp/slam/topo_slam.h"

namespace fp {

struct MappedGroundEvaluation {
  int events_on_ground = 0;
  std::optional<int> first_event_on_ground;  ///< 0-based event index
  std::optional<int> events_to_converge;     ///< counted from the first event on mapped ground
  int events_after_convergence = 0;          ///< on mapped ground, from convergence on
  int correct_after_convergence = 0;
  std::optional<double> accuracy_after_convergence;
};

MappedGroundEvaluation EvaluateOnMappedGround(const TopoMap& map,
                                              const std::vector<EventOutcome>& trace, double radius,
                                              double entropy_threshold);

}  // namespace fp
