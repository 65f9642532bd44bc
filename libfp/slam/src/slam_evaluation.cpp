#include "fp/slam/slam_evaluation.h"

#include <cmath>
#include <map>

namespace fp {

std::optional<Pose2D> NodeTruthPosition(const MapNode& node) {
  if (node.truth_poses.empty()) return std::nullopt;
  Pose2D mean;
  for (const Pose2D& p : node.truth_poses) {
    mean.x += p.x;
    mean.y += p.y;
  }
  mean.x /= static_cast<double>(node.truth_poses.size());
  mean.y /= static_cast<double>(node.truth_poses.size());
  return mean;
}

std::optional<SlamEvaluation> EvaluateSlam(const TopoMap& map,
                                           const std::vector<EventOutcome>& trace, double radius,
                                           double entropy_threshold) {
  SlamEvaluation ev;
  bool any_truth = false;
  for (const EventOutcome& o : trace) {
    if (!o.truth) continue;
    any_truth = true;
    if (o.best_node < 0 || static_cast<std::size_t>(o.best_node) >= map.size()) continue;
    const auto position = NodeTruthPosition(map.node(o.best_node));
    if (!position) continue;
    ++ev.evaluated_events;
    const bool correct =
        std::hypot(position->x - o.truth->pose.x, position->y - o.truth->pose.y) <= radius;
    if (!o.new_node) {
      ++ev.revisit_events;
      ev.correct_revisits += correct ? 1 : 0;
    }
    if (correct) {
      ++ev.correct_events;
      if (!ev.events_to_converge && o.entropy < entropy_threshold) {
        ev.events_to_converge = o.event + 1;
      }
    }
  }
  if (!any_truth) return std::nullopt;
  ev.accuracy =
      ev.evaluated_events ? static_cast<double>(ev.correct_events) / ev.evaluated_events : 0.0;
  ev.revisit_accuracy =
      ev.revisit_events ? static_cast<double>(ev.correct_revisits) / ev.revisit_events : 0.0;

  for (const MapNode& node : map.nodes()) {
    const auto position = NodeTruthPosition(node);
    if (!position) continue;
    std::map<int, int> rooms;
    for (int r : node.truth_rooms) {
      if (r >= 0) ++rooms[r];
    }
    int majority = -1;
    int best = 0;
    for (const auto& [room, count] : rooms) {
      if (count > best) best = count, majority = room;
    }
    for (std::size_t i = 0; i < node.truth_poses.size(); ++i) {
      ++ev.places;
      const int room = i < node.truth_rooms.size() ? node.truth_rooms[i] : -1;
      const bool pure = room >= 0 ? room == majority
                                  : std::hypot(node.truth_poses[i].x - position->x,
                                               node.truth_poses[i].y - position->y) <= radius;
      if (pure) ++ev.pure_places;
    }
  }
  ev.node_purity = ev.places ? static_cast<double>(ev.pure_places) / ev.places : 0.0;
  return ev;
}

}  // namespace fp
