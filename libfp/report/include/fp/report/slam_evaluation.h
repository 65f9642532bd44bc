// How well a topo-slam run did, measured against the ground truth (docs/outputs.md, report.json).
//  - A node's position is the mean true position of the places merged into it.
//  - An event is correctly localized when its believed node's position is within
//    `radius` (2 m by default) of the event's true position.
//  - accuracy = correctly localized events / events with a truth and a believed node;
//    revisit accuracy the same over the events that did not make a new node (a new node is
//    trivially where the robot is). That is the accuracy over known nodes (the report gives it
//    under both names).
//  - events_to_converge = the 1-based index of the first event that is correctly localized
//    while the belief is sure (H < α); absent if none is. A new node is sure and, until
//    merges move its position, right: in a mapping run this is the first node or one soon
//    after, hence events_to_converge_on_known_node, the same counted only on events that made
//    no new node.
//  - node purity = the share of all merged places that belong to their node: in the node's
//    most common room where rooms are known (room >= 0), else within `radius` of its position.
//  - loop closing: recall of true revisits, false merges, new nodes per distinct true place
//    (loop_closure_evaluation.h);
//  - global localization on mapped ground (mapped_ground_evaluation.h).
#pragma once

#include <optional>
#include <vector>

#include "fp/report/loop_closure_evaluation.h"
#include "fp/report/mapped_ground_evaluation.h"
#include "fp/slam/topo_map.h"
#include "fp/slam/topo_slam.h"

namespace fp {

struct SlamEvaluation {
  int evaluated_events = 0;  ///< events with a truth and a believed node with a position
  int correct_events = 0;
  double accuracy = 0.0;
  int revisit_events = 0;
  int correct_revisits = 0;
  double revisit_accuracy = 0.0;
  std::optional<int> events_to_converge;
  std::optional<int> events_to_converge_on_known_node;
  int places = 0;  ///< merged places with a truth, over all nodes
  int pure_places = 0;
  double node_purity = 0.0;
  LoopClosureEvaluation loop_closure;
  MappedGroundEvaluation mapped_ground;
};

/// Evaluates `trace` (all events of a run) against the map the run ended with; the map's nodes
/// carry the truth of their merged places. `entropy_threshold` is α. std::nullopt when no
/// event has a truth.
std::optional<SlamEvaluation> EvaluateSlam(const TopoMap& map,
                                           const std::vector<EventOutcome>& trace, double radius,
                                           double entropy_threshold,
                                           const LoopClosureOptions& loop_closure = {});

}  // namespace fp
