#include "fp/report/loop_closure_evaluation.h"

#include <gtest/gtest.h>

#include <vector>

namespace fp {
namespace {

// Event `index` (the next in the trace) believed at `best_node`, truly at (x, 0).
EventOutcome At(int index, int best_node, bool new_node, double x) {
  EventOutcome o;
  o.event = index;
  o.best_node = best_node;
  o.new_node = new_node;
  o.truth = TruthRecord{1.0 * index, {x, 0, 0}, -1, -1};
  return o;
}

// Events 0..n-1 each make node i at x = 2 i: distinct places, none a revisit of another.
std::vector<EventOutcome> NewNodesOnALine(int n) {
  std::vector<EventOutcome> trace;
  for (int i = 0; i < n; ++i) trace.push_back(At(i, i, true, 2.0 * i));
  return trace;
}

TEST(LoopClosureEvaluation, DefaultsAreTheReportedOnes) {
  const LoopClosureOptions o;
  EXPECT_EQ(o.lag_events, 5);
  EXPECT_DOUBLE_EQ(o.revisit_radius, 1.5);
  EXPECT_DOUBLE_EQ(o.node_radius, 3.0);
}

TEST(LoopClosureEvaluation, RevisitRecognisedAndRevisitMissed) {
  std::vector<EventOutcome> trace = NewNodesOnALine(5);  // x = 0, 2, 4, 6, 8
  trace.push_back(At(5, 0, false, 0.5));  // back at event 0 (exactly L back), merged into it
  trace.push_back(At(6, 5, true, 2.3));   // back at event 1, but a new node
  const LoopClosureEvaluation ev = EvaluateLoopClosures(trace);
  EXPECT_EQ(ev.true_revisits, 2);
  EXPECT_EQ(ev.recognised, 1);
  ASSERT_TRUE(ev.recall);
  EXPECT_DOUBLE_EQ(*ev.recall, 0.5);
  EXPECT_EQ(ev.merges, 1);
  EXPECT_EQ(ev.false_merges, 0);
  EXPECT_DOUBLE_EQ(ev.false_merge_rate.value(), 0.0);
}

TEST(LoopClosureEvaluation, FalseMergeIsAMergeWhoseHeldEventsAreAllFar) {
  std::vector<EventOutcome> trace = NewNodesOnALine(6);  // x = 0, 2, .., 10
  trace.push_back(At(6, 0, false, 6.0));                 // into node 0, held only at x = 0: false
  trace.push_back(At(7, 2, false, 0.5));   // a revisit of x = 0 merged into node 2 (x = 4)
  trace.push_back(At(8, 3, false, 3.5));   // node 3 holds x = 6 (event 3), 2.5 m: right
  trace.push_back(At(9, 9, false, 5.0));   // a node no event ever held: not a merge
  trace.push_back(At(12, 0, false, 6.5));  // node 0 now holds x = 0 and x = 6: right
  const LoopClosureEvaluation ev = EvaluateLoopClosures(trace);
  EXPECT_EQ(ev.merges, 4);
  EXPECT_EQ(ev.false_merges, 2);
  EXPECT_DOUBLE_EQ(ev.false_merge_rate.value(), 0.5);
  // True revisits: x = 0.5 (of x = 0), 3.5 (of 2 and 4), 5 (of 4 and 6), 6.5 (of 6); recognised
  // only 3.5 and 6.5, merged into a node that holds an event within 3 m.
  EXPECT_EQ(ev.true_revisits, 4);
  EXPECT_EQ(ev.recognised, 2);
}

TEST(LoopClosureEvaluation, MergeIntoANodeHeldOnlyByRecentEventsIsNotAMerge) {
  // Creeping along at node 0: the same node, but no event L back holds it.
  std::vector<EventOutcome> trace = {At(0, 0, true, 0.0), At(1, 0, false, 0.1),
                                     At(2, 0, false, 0.2), At(3, 0, false, 0.3),
                                     At(4, 0, false, 0.4)};
  const LoopClosureEvaluation ev = EvaluateLoopClosures(trace);
  EXPECT_EQ(ev.true_revisits, 0);
  EXPECT_EQ(ev.merges, 0);
  EXPECT_FALSE(ev.recall);
  EXPECT_FALSE(ev.false_merge_rate);
  EXPECT_EQ(ev.distinct_places, 1);
  EXPECT_DOUBLE_EQ(ev.nodes_per_place.value(), 1.0);

  trace.push_back(At(5, 0, false, 0.5));  // now event 0 is L back: a recognised revisit
  const LoopClosureEvaluation later = EvaluateLoopClosures(trace);
  EXPECT_EQ(later.merges, 1);
  EXPECT_EQ(later.recognised, 1);
}

TEST(LoopClosureEvaluation, AMissedRevisitMadeANewNodeOrTurnedRoundIntoARecentOne) {
  std::vector<EventOutcome> trace = NewNodesOnALine(5);  // x = 0, 2, 4, 6, 8
  trace.push_back(At(5, 5, true, 9.0));                  // on to a dead end: node 5
  trace.push_back(At(6, 5, false, 8.8));   // turned round there: node 5, made 1 event ago
  trace.push_back(At(7, 4, false, 8.2));   // back at event 4, 3 events ago: not a revisit
  trace.push_back(At(8, 6, true, 6.2));    // back at event 3 (5 back), but a new node
  trace.push_back(At(9, 5, false, 8.0));   // event 4 is 5 back, node 5 (events 5, 6) 1 m off
  trace.push_back(At(10, 0, false, 0.0));  // back at event 0, merged into its node
  const LoopClosureEvaluation ev = EvaluateLoopClosures(trace);
  EXPECT_EQ(ev.true_revisits, 3);            // events 8, 9 and 10
  EXPECT_EQ(ev.recognised, 1);               // event 10
  EXPECT_EQ(ev.missed_as_new_node, 1);       // event 8
  EXPECT_EQ(ev.missed_into_recent_node, 1);  // event 9: node 5 is near, only events 5–6 hold it
}

TEST(LoopClosureEvaluation, DistinctPlacesAreLeadersInEventOrder) {
  // 0 leads; 1.5 is within 1.5 m of it; 2.9 leads; 3 is 0.1 m from 2.9; 4.5 is 1.6 m from the
  // leader 2.9 (1.5 m from 3, which is no leader), so it leads.
  std::vector<EventOutcome> trace = {At(0, 0, true, 0.0), At(1, 1, true, 1.5), At(2, 2, true, 2.9),
                                     At(3, 2, false, 3.0), At(4, 3, true, 4.5)};
  const LoopClosureEvaluation ev = EvaluateLoopClosures(trace);
  // Connected components would make one place of all five, a 1.5 m grid four.
  EXPECT_EQ(ev.distinct_places, 3);
  EXPECT_EQ(ev.new_nodes, 4);
  EXPECT_DOUBLE_EQ(ev.nodes_per_place.value(), 4.0 / 3.0);
}

TEST(LoopClosureEvaluation, EventsWithoutTruthAreLeftOutEverywhere) {
  std::vector<EventOutcome> trace = NewNodesOnALine(6);
  trace[0].truth.reset();                 // node 0 holds no event with a truth
  trace.push_back(At(6, 0, false, 0.0));  // so this is neither a merge nor a revisit
  EventOutcome blind = At(7, 1, false, 2.0);
  blind.truth.reset();  // would be a recognised revisit of event 1
  trace.push_back(blind);
  const LoopClosureEvaluation ev = EvaluateLoopClosures(trace);
  EXPECT_EQ(ev.merges, 0);
  EXPECT_EQ(ev.true_revisits, 0);
  EXPECT_EQ(ev.new_nodes, 5);
  EXPECT_EQ(ev.distinct_places, 6);  // x = 0 still one: at event 6
}

TEST(LoopClosureEvaluation, OptionsChangeTheLagAndRadii) {
  std::vector<EventOutcome> trace = {At(0, 0, true, 0.0), At(1, 1, true, 2.0),
                                     At(2, 0, false, 1.0)};
  LoopClosureOptions o;
  o.lag_events = 2;
  o.revisit_radius = 1.0;
  o.node_radius = 0.5;
  const LoopClosureEvaluation ev = EvaluateLoopClosures(trace, o);
  EXPECT_EQ(ev.true_revisits, 1);
  EXPECT_EQ(ev.merges, 1);
  EXPECT_EQ(ev.false_merges, 1);  // held at 1 m, beyond 0.5 m
  EXPECT_EQ(ev.recognised, 0);
  EXPECT_EQ(ev.options.lag_events, 2);
}

}  // namespace
}  // namespace fp
