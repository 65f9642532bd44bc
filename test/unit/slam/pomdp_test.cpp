#include "fp/slam/pomdp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "fp/common/error.h"
#include "fp/slam/node_grid.h"
#include "fp/test/hand_made_maps.h"

namespace fp {
namespace {

using test::ThreeNodeLine;

TEST(Pomdp, OneStepOnAHandMadeMapEqualsTheHandComputedBelief) {
  const TopoMap map = ThreeNodeLine();
  MotionModelOptions o;
  o.unmodelled_move_weight = 0.1;
  o.odometry_sigma = 0.5;
  o.odometry_sigma_relative = 0.0;
  o.new_place_weight = 0.2;
  // The robot was surely at node 0 and drove 2 m (distance only: no displacement).
  Drive drive;
  drive.distance = 2.0;
  const BeliefPrediction pred = PredictBelief(map, {1.0, 0.0, 0.0}, drive, 0, o);
  const double stay = std::exp(-0.5 * 16.0);   // Gaussian weight of "stayed" (z = 2 / 0.5)
  const double go = 1.0;                       // weight of the 2 m edge to node 1
  const double total = stay + go + 0.1 + 0.2;  // + an unmodelled move + a new place
  const double t00 = (stay + 0.1 / 3) / total;
  const double t01 = (go + 0.1 / 3) / total;
  const double t02 = (0.1 / 3) / total;
  const double tnew = 0.2 / total;
  EXPECT_NEAR(pred.nodes[0], t00, 1e-12);
  EXPECT_NEAR(pred.nodes[1], t01, 1e-12);
  EXPECT_NEAR(pred.nodes[2], t02, 1e-12);
  EXPECT_NEAR(pred.new_place, tnew, 1e-12);
  EXPECT_NEAR(t00 + t01 + t02 + tnew, 1.0, 1e-12);
  // Observation: costs 1.0, 0.2, 0.2 with τ = 2 (and a new place at cost 3).
  const std::vector<double> prior = {t00, t01, t02, tnew};
  const std::vector<double> ll = {-0.5, -0.1, -0.1, -1.5};
  const std::vector<double> post = UpdateBelief(prior, ll);
  const double z =
      t00 * std::exp(-0.5) + t01 * std::exp(-0.1) + t02 * std::exp(-0.1) + tnew * std::exp(-1.5);
  EXPECT_NEAR(post[0], t00 * std::exp(-0.5) / z, 1e-12);
  EXPECT_NEAR(post[1], t01 * std::exp(-0.1) / z, 1e-12);
  EXPECT_NEAR(post[2], t02 * std::exp(-0.1) / z, 1e-12);
  EXPECT_NEAR(post[3], tnew * std::exp(-1.5) / z, 1e-12);
  EXPECT_NEAR(Entropy({0.5, 0.5}), std::log(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(Entropy({1.0, 0.0}), 0.0);
}

// Pooled mass (a sparse belief's pruned nodes) is spread over every node, as an unmodelled move
// is; the nodes the belief's own moves reach are listed once each, the others hold exactly the
// background.
TEST(Pomdp, PooledMassIsSpreadOverEveryNodeAndTheReachedNodesAreListed) {
  const TopoMap map = ThreeNodeLine();
  MotionModelOptions o;
  o.odometry_sigma_relative = 0.0;
  Drive drive;
  drive.distance = 2.0;
  const BeliefPrediction without = PredictBelief(map, {0.7, 0.0, 0.0}, drive, 0, o);
  const BeliefPrediction with = PredictBelief(map, {0.7, 0.0, 0.0}, drive, 0, o, 0.3);
  for (std::size_t s = 0; s < 3; ++s) EXPECT_NEAR(with.nodes[s], without.nodes[s] + 0.1, 1e-12);
  EXPECT_NEAR(with.background, without.background + 0.1, 1e-12);
  EXPECT_NEAR(with.new_place, without.new_place, 1e-12);
  double total = with.new_place;
  for (double p : with.nodes) total += p;
  EXPECT_NEAR(total, 1.0, 1e-12);
  // From node 0: it stays or drives its edge to node 1; node 2 is reached by no move.
  std::vector<int> reached = with.reached;
  std::sort(reached.begin(), reached.end());
  EXPECT_EQ(reached, (std::vector<int>{0, 1}));
  EXPECT_EQ(with.nodes[2], with.background);
}

// Runs of equal values (the nodes a sparse loop did not align) give what a value-by-value
// computation gives.
TEST(Pomdp, UpdateAndEntropyOverRunsOfEqualValuesEqualTheirDefinitions) {
  const std::vector<double> prior = {0.1, 0.05, 0.05, 0.05, 0.3, 0.05, 0.4};
  const std::vector<double> ll = {-1.0, -3.0, -3.0, -3.0, -0.5, -3.0, -2.0};
  const std::vector<double> post = UpdateBelief(prior, ll);
  double z = 0.0;
  for (std::size_t i = 0; i < prior.size(); ++i) z += prior[i] * std::exp(ll[i]);
  double h = 0.0;
  for (std::size_t i = 0; i < prior.size(); ++i) {
    const double p = prior[i] * std::exp(ll[i]) / z;
    EXPECT_NEAR(post[i], p, 1e-15);
    h -= p * std::log(p);
  }
  EXPECT_NEAR(Entropy(post), h, 1e-15);
}
TEST(Pomdp, TheDrivesDirectionTellsTheEdgesApart) {
  TopoMap map = ThreeNodeLine();  // nodes on a line, 2 m apart
  for (int i = 0; i < 3; ++i) map.node(i).pose = {2.0 * i, 0.0, 0.0};
  MotionModelOptions o;
  o.odometry_sigma_relative = 0.0;
  Drive ahead;
  ahead.distance = 2.0;
  ahead.has_displacement = true;
  ahead.dx = 2.0;
  // From node 1, 2 m in +x: to node 2, not back to node 0 (both edges are 2 m long).
  const BeliefPrediction p = PredictBelief(map, {0.0, 1.0, 0.0}, ahead, 0, o);
  EXPECT_GT(p.nodes[2], 0.8);
  EXPECT_LT(p.nodes[0], 0.05);
  // Nodes of another session (first_same_frame_node = 3): only the distance counts.
  const BeliefPrediction q = PredictBelief(map, {0.0, 1.0, 0.0}, ahead, 3, o);
  EXPECT_NEAR(q.nodes[0], q.nodes[2], 1e-12);
}

TEST(Pomdp, ADriveStartsWhereTheRobotStoodNotAtTheNodesPose) {
  TopoMap map = ThreeNodeLine();  // nodes on a line, 2 m apart
  for (int i = 0; i < 3; ++i) map.node(i).pose = {2.0 * i, 0.0, 0.0};
  MotionModelOptions o;
  o.odometry_sigma_relative = 0.0;
  // The robot, believed at node 0, stood 1.2 m past it and drove 0.8 m on in +x.
  Drive d;
  d.distance = 0.8;
  d.has_displacement = true;
  d.dx = 0.8;
  const BeliefPrediction from_pose = PredictBelief(map, {1.0, 0.0, 0.0}, d, 0, o);
  EXPECT_GT(from_pose.nodes[0], from_pose.nodes[1]);  // 0.8 m from node 0's pose: still there
  d.has_start = true;
  d.start_x = 1.2;
  const BeliefPrediction from_robot = PredictBelief(map, {1.0, 0.0, 0.0}, d, 0, o);
  EXPECT_GT(from_robot.nodes[1], 0.8);  // 2.0 m from node 0's pose: at node 1
  EXPECT_LT(from_robot.nodes[0], 0.05);
}

TEST(Pomdp, UnexplainedDriveGoesToANewPlaceOrSpreadsTheBelief) {
  const TopoMap map = ThreeNodeLine();
  MotionModelOptions o;
  o.odometry_sigma_relative = 0.0;
  o.odometry_sigma = 0.01;
  Drive far;
  far.distance = 50.0;
  // Nothing explains a 50 m drive: a new place or a jump to any node, by their weights.
  const BeliefPrediction to_new = PredictBelief(map, {1.0, 0.0, 0.0}, far, 0, o);
  const double w = o.new_place_weight + o.unmodelled_move_weight;
  EXPECT_NEAR(to_new.new_place, o.new_place_weight / w, 1e-9);
  for (double p : to_new.nodes) EXPECT_NEAR(p, o.unmodelled_move_weight / w / 3, 1e-9);
  o.new_place_weight = 0.0;
  const BeliefPrediction spread = PredictBelief(map, {1.0, 0.0, 0.0}, far, 0, o);
  for (double p : spread.nodes) EXPECT_NEAR(p, 1.0 / 3, 1e-12);
}

// A square loop driven in one session, 2 m a side: nodes 0 (0, 0), 1 (2, 0), 2 (2, 2), 3 (0, 2),
// each made after 2 m more of driving, joined 0 – 1 – 2 – 3 but not 3 – 0: the loop is not
// closed yet.
TopoMap OpenSquare() {
  TopoMap map;
  const Pose2D poses[] = {{0, 0, 0}, {2, 0, M_PI / 2}, {2, 2, M_PI}, {0, 2, -M_PI / 2}};
  for (int i = 0; i < 4; ++i) {
    MapNode n;
    n.pose = poses[i];
    n.driven_m = 2.0 * i;
    map.AddNode(n);
  }
  for (int i = 0; i < 3; ++i) map.AddTraversal(i, i + 1, {2, 0, M_PI / 2});
  return map;
}

// The drive from node 3 back to where node 0 was made: 2 m in −y.
Drive BackToTheStart() {
  Drive d;
  d.distance = 2.0;
  d.has_displacement = true;
  d.dx = 0.0;
  d.dy = -2.0;
  return d;
}

TEST(Pomdp, ANearMoveTakesTheDriveToANodeNoEdgeJoins) {
  const TopoMap map = OpenSquare();
  const MotionModelOptions o;
  const BeliefPrediction p = PredictBelief(map, {0, 0, 0, 1}, BackToTheStart(), 0, o);
  double mass = 0.0;
  for (double q : p.nodes) mass += q;
  // Node 0 is where the drive leads, though no edge says so: it gets most of the node mass.
  EXPECT_GT(p.nodes[0], 0.5 * mass);
  for (int t = 1; t < 4; ++t) EXPECT_GT(p.nodes[0], 3 * p.nodes[t]) << "node " << t;
  // The new place still gets its share (normalised with the near move's weight).
  EXPECT_GT(p.new_place, 0.1);
  EXPECT_NEAR(mass + p.new_place, 1.0, 1e-12);
}

TEST(Pomdp, ANodeMadeLongerAgoGetsLessOfTheNearMove) {
  const TopoMap recent = OpenSquare();
  TopoMap long_ago = OpenSquare();
  // The same offset, but 60 m driven since node 0 instead of 6: its pose has drifted more.
  long_ago.node(3).driven_m = 60.0;
  const MotionModelOptions o;
  const BeliefPrediction near = PredictBelief(recent, {0, 0, 0, 1}, BackToTheStart(), 0, o);
  const BeliefPrediction far = PredictBelief(long_ago, {0, 0, 0, 1}, BackToTheStart(), 0, o);
  EXPECT_LT(far.nodes[0], 0.8 * near.nodes[0]);
  // What it loses goes to the other moves: a new place is now more likely.
  EXPECT_GT(far.new_place, near.new_place);
  // Without drift σ is an edge's, from the offset alone: more even than the recent map gives.
  MotionModelOptions no_drift;
  no_drift.drift_per_metre = 0.0;
  const BeliefPrediction exact =
      PredictBelief(long_ago, {0, 0, 0, 1}, BackToTheStart(), 0, no_drift);
  EXPECT_GT(exact.nodes[0], near.nodes[0]);
}

TEST(Pomdp, WithoutNearMovesAnUnjoinedNodeGetsOnlyTheUniformShare) {
  const TopoMap map = OpenSquare();
  MotionModelOptions o;
  o.near_move_weight = 0.0;
  const BeliefPrediction p = PredictBelief(map, {0, 0, 0, 1}, BackToTheStart(), 0, o);
  // From node 3: stay (2 m off, σ = 0.5) or the edge to node 2 (expected (2, 0), σ = 0.9), else
  // a new place or an unmodelled move shared by the 4 nodes.
  const double stay = std::exp(-0.5 * 16.0);
  const double miss = std::hypot(0.0 - 2.0, -2.0 - 0.0) / (0.5 + 0.2 * 2.0);
  const double edge = std::exp(-0.5 * miss * miss);
  const double total = stay + edge + o.new_place_weight + o.unmodelled_move_weight;
  const double uniform = o.unmodelled_move_weight / total / 4;
  EXPECT_NEAR(p.nodes[0], uniform, 1e-12);
  EXPECT_NEAR(p.nodes[1], uniform, 1e-12);
  EXPECT_NEAR(p.nodes[2], edge / total + uniform, 1e-12);
  EXPECT_NEAR(p.nodes[3], stay / total + uniform, 1e-12);
  EXPECT_NEAR(p.new_place, o.new_place_weight / total, 1e-12);
  // Nodes of another session (their poses say nothing of this drive) have no near moves either.
  const BeliefPrediction other = PredictBelief(map, {0, 0, 0, 1}, BackToTheStart(), 4, {});
  EXPECT_DOUBLE_EQ(other.nodes[0], other.nodes[1]);
}

TEST(Pomdp, ANearMoveVaguerThanTheMaximumIsLeftOut) {
  TopoMap long_ago = OpenSquare();
  // 1000 m driven since node 0: σ = 0.5 + 0.2 · 2 + 0.015 · 994 > 15 m, above the default 10.
  long_ago.node(3).driven_m = 1000.0;
  const MotionModelOptions o;
  const BeliefPrediction left_out = PredictBelief(long_ago, {0, 0, 0, 1}, BackToTheStart(), 0, o);
  EXPECT_DOUBLE_EQ(left_out.nodes[0], left_out.nodes[1]);  // the uniform share alone
  MotionModelOptions vaguer = o;
  vaguer.near_move_max_sigma = 20.0;
  const BeliefPrediction kept = PredictBelief(long_ago, {0, 0, 0, 1}, BackToTheStart(), 0, vaguer);
  EXPECT_GT(kept.nodes[0], left_out.nodes[0]);  // the near move's weight, small as it is
}

// A large map of one session: nodes scattered over `extent` metres (a few with poses far out or
// not finite), a chain of edges, driven distances that grow along it.
TopoMap ScatteredMap(std::mt19937& rng, int nodes, double extent) {
  TopoMap map;
  std::uniform_real_distribution<double> coordinate(0.0, extent), turn(-M_PI, M_PI);
  for (int i = 0; i < nodes; ++i) {
    MapNode n;
    n.pose = {coordinate(rng), coordinate(rng), turn(rng)};
    if (i % 500 == 7) n.pose.x = 1e12;  // beyond every cell
    if (i % 700 == 11) n.pose.y = std::nan("");
    n.driven_m = 1.5 * i + coordinate(rng) * 0.01;
    map.AddNode(n);
    if (i > 0) map.AddTraversal(i - 1, i, {1.5, 0.0, 0.0});
  }
  return map;
}

TEST(Pomdp, ANodeGridGivesTheSamePredictionBitForBit) {
  std::mt19937 rng(5);
  for (const double extent : {30.0, 400.0}) {
    const TopoMap map = ScatteredMap(rng, 2000, extent);
    for (const int first : {0, 600}) {
      NodeGrid grid(extent > 100 ? 16.0 : 4.0);
      grid.Reset(map, first);
      for (int trial = 0; trial < 6; ++trial) {
        std::vector<double> belief(map.size(), 0.0);
        for (int k = 0; k < 8; ++k) belief[rng() % map.size()] += 0.125;
        std::uniform_real_distribution<double> step(-3.0, 3.0), spot(0.0, extent);
        Drive d;
        d.has_displacement = true;
        d.dx = step(rng);
        d.dy = step(rng);
        d.distance = std::hypot(d.dx, d.dy);
        d.has_start = trial % 2 == 0;
        d.start_x = spot(rng);
        d.start_y = spot(rng);
        MotionModelOptions o;
        if (trial == 5) o.near_move_max_sigma = 1e9;  // the grid's whole-map fallback
        const BeliefPrediction linear = PredictBelief(map, belief, d, first, o, 0.01);
        const BeliefPrediction gridded = PredictBelief(map, belief, d, first, o, 0.01, &grid);
        ASSERT_EQ(gridded.nodes, linear.nodes) << "extent " << extent << " trial " << trial;
        ASSERT_EQ(gridded.reached, linear.reached);
        ASSERT_EQ(gridded.new_place, linear.new_place);
        ASSERT_EQ(gridded.background, linear.background);
        if (extent > 100 && trial != 5) {
          EXPECT_LT(linear.reached.size(), map.size() / 4);  // near moves stay near
        }
      }
      NodeGrid stale(16.0);
      stale.Reset(map, first + 1);
      EXPECT_THROW(
          PredictBelief(map, std::vector<double>(map.size(), 0.0), Drive{}, first, {}, 0.0, &stale),
          Error);
    }
  }
}

TEST(NodeGrid, WithinHoldsEveryNodeInTheDiscAndNodesComeInOrder) {
  std::mt19937 rng(9);
  const TopoMap map = ScatteredMap(rng, 3000, 200.0);
  NodeGrid grid(8.0);
  grid.Reset(map, 100);
  EXPECT_EQ(grid.size(), map.size() - 100);
  for (int q = 0; q < 50; ++q) {
    const double x = (rng() % 2400) / 10.0 - 20.0, y = (rng() % 2400) / 10.0 - 20.0;
    const double r = (rng() % 400) / 10.0;
    std::vector<int> got;
    grid.Within(x, y, r, got);
    std::sort(got.begin(), got.end());
    ASSERT_TRUE(std::adjacent_find(got.begin(), got.end()) == got.end());  // each node once
    for (int id = 100; id < static_cast<int>(map.size()); ++id) {
      const Pose2D& p = map.node(id).pose;
      const bool inside = std::hypot(p.x - x, p.y - y) <= r;
      const bool odd = !std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > 1e6;
      if (inside || odd) {
        ASSERT_TRUE(std::binary_search(got.begin(), got.end(), id)) << "node " << id;
      }
    }
  }
  EXPECT_THROW(grid.Add(map, 5), Error);  // not the next node
  EXPECT_THROW(NodeGrid(0.0), Error);
}

// Likelihoods that are not numbers (a temperature that overflowed -cost/τ) give no belief: an
// error, never NaN in the trace.
TEST(Pomdp, UpdateBeliefRefusesLikelihoodsThatAreNotFinite) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(UpdateBelief({0.5, 0.5}, {-inf, -inf}), Error);
  EXPECT_THROW(UpdateBelief({0.5, 0.5}, {0.0, std::nan("")}), Error);
  EXPECT_THROW(UpdateBelief({0.5, 0.5}, {inf, 0.0}), Error);
  const std::vector<double> post = UpdateBelief({0.5, 0.5}, {-inf, 0.0});
  EXPECT_DOUBLE_EQ(post[1], 1.0);
}

}  // namespace
}  // namespace fp
