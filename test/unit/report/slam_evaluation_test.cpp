#include "fp/report/slam_evaluation.h"

#include <gtest/gtest.h>

#include <vector>

namespace fp {
namespace {

constexpr double kAlpha = 0.5;

EventOutcome Event(int index, int best_node, bool new_node, double x, double entropy) {
  EventOutcome o;
  o.event = index;
  o.best_node = best_node;
  o.new_node = new_node;
  o.map_written = true;
  o.entropy = entropy;
  o.truth = TruthRecord{1.0 * index, {x, 0, 0}, -1, -1};
  return o;
}

// Node i at the mean of the true positions (on the x axis) merged into it.
TopoMap MapWithTruth(const std::vector<std::vector<double>>& xs) {
  TopoMap map;
  for (const auto& node_xs : xs) {
    MapNode n;
    for (double x : node_xs) {
      n.truth_poses.push_back({x, 0, 0});
      n.truth_rooms.push_back(-1);
    }
    map.AddNode(n);
  }
  return map;
}

TEST(SlamEvaluation, ConvergenceOnKnownNodeSkipsNewNodesUnsureAndWrongEvents) {
  // Node 0 at x = 0.5 (its places 0, 0.5, 1), node 1 at x = 5 (its places 10 and 0).
  const TopoMap map = MapWithTruth({{0, 0.5, 1}, {10, 0}});
  const std::vector<EventOutcome> trace = {
      Event(0, 0, true, 0, 0),       // the first node: right and sure, trivially
      Event(1, 1, true, 10, 0),      // a new node
      Event(2, 0, false, 0.5, 0.9),  // right but unsure
      Event(3, 1, false, 0, 0.1),    // sure but 5 m from node 1
      Event(4, 0, false, 1, 0.1),    // right and sure on a known node
      Event(5, 0, false, 0, 0.1)};
  const auto ev = EvaluateSlam(map, trace, 2.0, kAlpha);
  ASSERT_TRUE(ev);
  EXPECT_EQ(ev->events_to_converge, 1);
  EXPECT_EQ(ev->events_to_converge_on_known_node, 5);
  EXPECT_EQ(ev->revisit_events, 4);  // the accuracy over known nodes
  EXPECT_EQ(ev->correct_revisits, 3);
  EXPECT_DOUBLE_EQ(ev->revisit_accuracy, 0.75);
}

TEST(SlamEvaluation, NoConvergenceOnKnownNodeWhenOnlyNewNodesAreSure) {
  const TopoMap map = MapWithTruth({{0}, {3}, {0}});
  const std::vector<EventOutcome> trace = {Event(0, 0, true, 0, 0), Event(1, 1, true, 3, 0),
                                           Event(2, 0, false, 0.2, 0.7),  // unsure
                                           Event(3, 2, true, 0, 0)};
  const auto ev = EvaluateSlam(map, trace, 2.0, kAlpha);
  ASSERT_TRUE(ev);
  EXPECT_EQ(ev->events_to_converge, 1);
  EXPECT_FALSE(ev->events_to_converge_on_known_node);
}

TEST(SlamEvaluation, EventsWithoutTruthOrNodePositionAreLeftOut) {
  TopoMap map = MapWithTruth({{0}, {}});  // node 1 has no true position (a --map-in map)
  std::vector<EventOutcome> trace = {Event(0, 0, true, 0, 0), Event(1, 0, false, 0, 0),
                                     Event(2, 1, false, 0, 0)};
  trace[1].truth.reset();
  const auto ev = EvaluateSlam(map, trace, 2.0, kAlpha);
  ASSERT_TRUE(ev);
  EXPECT_EQ(ev->evaluated_events, 1);
  EXPECT_EQ(ev->revisit_events, 0);
  EXPECT_FALSE(ev->events_to_converge_on_known_node);
}

}  // namespace
}  // namespace fp
