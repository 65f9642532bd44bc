#include "fp/report/mapped_ground_evaluation.h"

#include <cmath>

#include "fp/report/node_truth.h"

namespace fp {
namespace {

bool Within(const Pose2D& a, const Pose2D& b, double radius) {
  return std::hypot(a.x - b.x, a.y - b.y) <= radius;
}

}  // namespace

MappedGroundEvaluation EvaluateOnMappedGround(const TopoMap& map,
                                              const std::vector<EventOutcome>& trace, double radius,
                                              double entropy_threshold) {
  std::vector<std::optional<Pose2D>> nodes;
  for (const MapNode& node : map.nodes()) nodes.push_back(NodeTruthPosition(node));
  MappedGroundEvaluation ev;
  std::optional<std::size_t> converged;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const EventOutcome& o = trace[i];
    if (!o.truth) continue;
    bool on_ground = false;
    for (const auto& p : nodes) on_ground = on_ground || (p && Within(*p, o.truth->pose, radius));
    if (!on_ground) continue;
    ++ev.events_on_ground;
    if (!ev.first_event_on_ground) ev.first_event_on_ground = static_cast<int>(i);
    const bool known = o.best_node >= 0 && static_cast<std::size_t>(o.best_node) < nodes.size();
    const auto& believed = known ? nodes[static_cast<std::size_t>(o.best_node)] : std::nullopt;
    const bool correct = believed && Within(*believed, o.truth->pose, radius);
    if (!converged && correct && o.entropy < entropy_threshold) {
      converged = i;
      ev.events_to_converge = static_cast<int>(i) - *ev.first_event_on_ground + 1;
    }
    if (!converged) continue;
    ++ev.events_after_convergence;
    ev.correct_after_convergence += correct ? 1 : 0;
  }
  if (ev.events_after_convergence > 0) {
    ev.accuracy_after_convergence =
        static_cast<double>(ev.correct_after_convergence) / ev.events_after_convergence;
  }
  return ev;
}

}  // namespace fp
