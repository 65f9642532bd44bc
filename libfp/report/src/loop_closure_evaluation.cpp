#include "fp/report/loop_closure_evaluation.h"

#include <algorithm>
#include <cmath>

namespace fp {
namespace {

// An event with a truth, as the figures see it.
struct TrueEvent {
  int index = 0;
  int best_node = -1;
  bool new_node = false;
  double x = 0.0, y = 0.0;
};

std::vector<TrueEvent> WithTruth(const std::vector<EventOutcome>& trace) {
  std::vector<TrueEvent> out;
  for (const EventOutcome& o : trace) {
    if (!o.truth) continue;
    out.push_back({o.event, o.best_node, o.new_node, o.truth->pose.x, o.truth->pose.y});
  }
  return out;
}

double Distance(const TrueEvent& a, const TrueEvent& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

std::optional<double> Ratio(int part, int whole) {
  if (whole == 0) return std::nullopt;
  return static_cast<double>(part) / whole;
}

// What the events at least `lag` before event i say about it.
struct Past {
  bool true_revisit = false;  ///< some earlier event within the revisit radius
  bool held = false;          ///< i's best node holds an earlier event
  bool held_near = false;     ///< ... one within the node radius
  /// i's best node is that of one of the last lag − 1 events, within the node radius.
  bool recent_near = false;
};

Past LookBack(const std::vector<TrueEvent>& events, std::size_t i, const LoopClosureOptions& o) {
  Past past;
  const TrueEvent& e = events[i];
  for (std::size_t j = 0; j < i; ++j) {
    const TrueEvent& earlier = events[j];
    const double d = Distance(e, earlier);
    if (earlier.index > e.index - o.lag_events) {
      past.recent_near =
          past.recent_near ||
          (e.best_node >= 0 && earlier.best_node == e.best_node && d <= o.node_radius);
      continue;
    }
    past.true_revisit = past.true_revisit || d <= o.revisit_radius;
    if (e.best_node < 0 || earlier.best_node != e.best_node) continue;
    past.held = true;
    past.held_near = past.held_near || d <= o.node_radius;
  }
  return past;
}

int DistinctPlaces(const std::vector<TrueEvent>& events, double radius) {
  std::vector<const TrueEvent*> leaders;
  for (const TrueEvent& e : events) {
    const bool known = std::any_of(leaders.begin(), leaders.end(),
                                   [&](const TrueEvent* l) { return Distance(e, *l) <= radius; });
    if (!known) leaders.push_back(&e);
  }
  return static_cast<int>(leaders.size());
}

}  // namespace

LoopClosureEvaluation EvaluateLoopClosures(const std::vector<EventOutcome>& trace,
                                           const LoopClosureOptions& options) {
  LoopClosureEvaluation ev;
  ev.options = options;
  const std::vector<TrueEvent> events = WithTruth(trace);
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Past past = LookBack(events, i, options);
    const bool merged = !events[i].new_node && past.held;
    ev.true_revisits += past.true_revisit ? 1 : 0;
    const bool recognised = past.true_revisit && merged && past.held_near;
    ev.recognised += recognised ? 1 : 0;
    ev.missed_as_new_node += past.true_revisit && events[i].new_node ? 1 : 0;
    ev.missed_into_recent_node +=
        past.true_revisit && !events[i].new_node && !past.held && past.recent_near ? 1 : 0;
    ev.merges += merged ? 1 : 0;
    ev.false_merges += merged && !past.held_near ? 1 : 0;
    ev.new_nodes += events[i].new_node ? 1 : 0;
  }
  ev.distinct_places = DistinctPlaces(events, options.revisit_radius);
  ev.recall = Ratio(ev.recognised, ev.true_revisits);
  ev.false_merge_rate = Ratio(ev.false_merges, ev.merges);
  ev.nodes_per_place = Ratio(ev.new_nodes, ev.distinct_places);
  return ev;
}

}  // namespace fp
