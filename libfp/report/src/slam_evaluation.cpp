#include "fp/report/slam_evaluation.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "fp/report/node_truth.h"

namespace fp {
namespace {

// Whether the believed node of `o` lies within `radius` of the event's true position;
// std::nullopt when that cannot be judged (no truth, no node, a node without a true position).
std::optional<bool> CorrectlyLocalized(const TopoMap& map, const EventOutcome& o, double radius) {
  if (!o.truth) return std::nullopt;
  if (o.best_node < 0 || static_cast<std::size_t>(o.best_node) >= map.size()) return std::nullopt;
  const auto position = NodeTruthPosition(map.node(o.best_node));
  if (!position) return std::nullopt;
  return std::hypot(position->x - o.truth->pose.x, position->y - o.truth->pose.y) <= radius;
}

double Share(int part, int whole) {
  return whole ? static_cast<double>(part) / whole : 0.0;
}

void EvaluateLocalization(const TopoMap& map, const std::vector<EventOutcome>& trace, double radius,
                          double entropy_threshold, SlamEvaluation& ev) {
  for (const EventOutcome& o : trace) {
    const std::optional<bool> correct = CorrectlyLocalized(map, o, radius);
    if (!correct) continue;
    ++ev.evaluated_events;
    if (!o.new_node) {
      ++ev.revisit_events;
      ev.correct_revisits += *correct ? 1 : 0;
    }
    if (!*correct) continue;
    ++ev.correct_events;
    if (!(o.entropy < entropy_threshold)) continue;  // not sure
    if (!ev.events_to_converge) ev.events_to_converge = o.event + 1;
    if (!o.new_node && !ev.events_to_converge_on_known_node) {
      ev.events_to_converge_on_known_node = o.event + 1;
    }
  }
  ev.accuracy = Share(ev.correct_events, ev.evaluated_events);
  ev.revisit_accuracy = Share(ev.correct_revisits, ev.revisit_events);
}

// The most common known room (>= 0) of a node's places; -1 when none is known.
int MajorityRoom(const MapNode& node) {
  std::map<int, int> rooms;
  for (int r : node.truth_rooms) {
    if (r >= 0) ++rooms[r];
  }
  int majority = -1;
  int best = 0;
  for (const auto& [room, count] : rooms) {
    if (count > best) best = count, majority = room;
  }
  return majority;
}

void EvaluatePurity(const TopoMap& map, double radius, SlamEvaluation& ev) {
  for (const MapNode& node : map.nodes()) {
    const auto position = NodeTruthPosition(node);
    if (!position) continue;
    const int majority = MajorityRoom(node);
    for (std::size_t i = 0; i < node.truth_poses.size(); ++i) {
      ++ev.places;
      const int room = i < node.truth_rooms.size() ? node.truth_rooms[i] : -1;
      const bool pure = room >= 0 ? room == majority
                                  : std::hypot(node.truth_poses[i].x - position->x,
                                               node.truth_poses[i].y - position->y) <= radius;
      if (pure) ++ev.pure_places;
    }
  }
  ev.node_purity = Share(ev.pure_places, ev.places);
}

}  // namespace

std::optional<SlamEvaluation> EvaluateSlam(const TopoMap& map,
                                           const std::vector<EventOutcome>& trace, double radius,
                                           double entropy_threshold,
                                           const LoopClosureOptions& loop_closure) {
  const bool any_truth = std::any_of(trace.begin(), trace.end(),
                                     [](const EventOutcome& o) { return o.truth.has_value(); });
  if (!any_truth) return std::nullopt;
  SlamEvaluation ev;
  EvaluateLocalization(map, trace, radius, entropy_threshold, ev);
  EvaluatePurity(map, radius, ev);
  ev.loop_closure = EvaluateLoopClosures(trace, loop_closure);
  ev.mapped_ground = EvaluateOnMappedGround(map, trace, radius, entropy_threshold);
  return ev;
}

}  // namespace fp
