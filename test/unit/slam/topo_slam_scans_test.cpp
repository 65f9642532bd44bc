// TopoSlam with laser scans and fingerprints that tell nothing apart: what closes the loop is
// the near move to where the drifting odometry puts the robot, the scan check and the anchoring
// (topo_slam.h), as on the 180° laser logs whose fingerprints barely differ.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fp/report/loop_closure_evaluation.h"
#include "fp/report/node_pose_error.h"
#include "fp/report/slam_evaluation.h"
#include "fp/slam/topo_slam.h"
#include "fp/test/synthetic_scans.h"

namespace fp {
namespace {

// An irregular hall, 24 m × 14 m with notches and bays on some sides only, and two free-standing
// pieces inside: no symmetry ICP could slide along or that a 180° view could take for another
// spot turned round.
std::vector<test::Wall> Hall() {
  std::vector<test::Wall> walls = test::PolygonWalls({{0, 0},
                                                      {9, 0},
                                                      {9, -1.5},
                                                      {12, -1.5},
                                                      {12, 0},
                                                      {24, 0},
                                                      {24, 6},
                                                      {22, 6},
                                                      {22, 8},
                                                      {24, 8},
                                                      {24, 14},
                                                      {14, 14},
                                                      {13, 12.5},
                                                      {11, 14},
                                                      {0, 14},
                                                      {0, 9},
                                                      {1.5, 9},
                                                      {1.5, 7},
                                                      {0, 7}});
  for (const auto& piece : {test::PolygonWalls({{7, 6}, {8.5, 6}, {8.5, 7.5}, {7, 7.5}}),
                            test::PolygonWalls({{16, 6.5}, {18.5, 8.5}, {18, 9}})}) {
    walls.insert(walls.end(), piece.begin(), piece.end());
  }
  return walls;
}

// What a 180° laser (361 rays) at `pose` sees, in the robot frame.
PlaceScan Scan(const std::vector<test::Wall>& walls, const Pose2D& pose) {
  PlaceScan scan;
  for (int k = 0; k <= 360; ++k) {
    const double a = -M_PI / 2 + M_PI * k / 360.0;
    const double r = test::CastAmongWalls(walls, pose.x, pose.y, pose.phi + a);
    if (std::isfinite(r) && r < 30.0) scan.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return scan;
}

// A rectangular tour off the hall's centre (no spot looks like another turned round),
// counter-clockwise,, a pose every `step` metres.
std::vector<Pose2D> Tour(double step) {
  const std::vector<std::pair<double, double>> corners{{3, 2.5}, {18, 2.5}, {18, 10}, {3, 10}};
  std::vector<Pose2D> poses;
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const auto [x0, y0] = corners[c];
    const auto [x1, y1] = corners[(c + 1) % corners.size()];
    const double length = std::hypot(x1 - x0, y1 - y0);
    const double heading = std::atan2(y1 - y0, x1 - x0);
    for (double s = 0; s < length - 1e-9; s += step) {
      poses.push_back({x0 + (x1 - x0) * s / length, y0 + (y1 - y0) * s / length, heading});
    }
  }
  return poses;
}

// Events along `laps` laps of the tour, with odometry that turns 1 % too much and drives 3 % too
// far (`scale`, `turn`): after a lap (52 m) it is metres off.
std::vector<PlaceEvent> Drive(int laps, double t0, const Pose2D& odometry_start,
                              double scale = 1.03, double turn = 1.01) {
  const auto walls = Hall();
  const std::vector<Pose2D> tour = Tour(1.5);
  std::vector<PlaceEvent> events;
  Pose2D odometry = odometry_start;
  std::optional<Pose2D> last;
  for (int lap = 0; lap < laps; ++lap) {
    for (const Pose2D& truth : tour) {
      if (last) {
        Pose2D step = RelativePose(*last, truth);
        step.x *= scale, step.y *= scale, step.phi *= turn;
        odometry = ComposePose(odometry, step);
      }
      last = truth;
      PlaceEvent e;
      e.timestamp = t0 + static_cast<double>(events.size());
      e.odometry = odometry;
      e.scan = Scan(walls, truth);
      e.truth = TruthRecord{e.timestamp, truth, -1, -1};
      events.push_back(std::move(e));
    }
  }
  return events;
}

struct MappingRun {
  std::vector<EventOutcome> trace;
  TopoMap map;
  int loop_closures = 0;
};

MappingRun Mapping(const TopoSlamOptions& options, const std::vector<PlaceEvent>& events) {
  TopoSlam slam(options);
  MappingRun run;
  for (const PlaceEvent& e : events) run.trace.push_back(slam.Process(e));
  run.map = slam.map();
  run.loop_closures = slam.loop_closures();
  return run;
}

TEST(TopoSlamScans, ClosesTheLoopByScansWhereFingerprintsTellNothing) {
  const std::vector<PlaceEvent> events = Drive(2, 0.0, Pose2D{});
  const std::size_t per_lap = events.size() / 2;
  const MappingRun run = Mapping(TopoSlamOptions(), events);
  const LoopClosureEvaluation l = EvaluateLoopClosures(run.trace);
  ASSERT_GE(l.true_revisits, static_cast<int>(per_lap) - 5);
  EXPECT_GE(l.recognised, l.true_revisits * 9 / 10) << l.recognised << " of " << l.true_revisits;
  EXPECT_EQ(l.false_merges, 0);
  EXPECT_LE(run.map.size(), per_lap + per_lap / 5);  // the second lap makes (almost) no node
  EXPECT_GE(run.loop_closures, 1);
}

TEST(TopoSlamScans, ALoopThatClosesRelaxesTheNodesTowardsWhereTheyAre) {
  // Two laps with an odometry that turns 4 % too much: the first lap's nodes are made metres off,
  // where the drift put them; the loop closes early in the second, and relaxing the map moves
  // them back.
  const std::vector<PlaceEvent> events = Drive(2, 0.0, Pose2D{}, 1.03, 1.04);
  const auto error = [&](bool relax, std::vector<Pose2D>* as_made, int* relaxations) {
    TopoSlamOptions options;
    options.relaxation.relax = relax;
    TopoSlam slam(options);
    std::vector<EventOutcome> trace;
    for (const PlaceEvent& e : events) trace.push_back(slam.Process(e));
    if (as_made) *as_made = slam.poses_as_made();
    if (relaxations) *relaxations = slam.relaxations();
    const std::optional<NodePoseError> e = EvaluateNodePoses(slam.map(), slam.poses_as_made());
    return e ? e->rms_final_m : 1e9;
  };
  std::vector<Pose2D> as_made;
  int relaxations = 0;
  const double relaxed = error(true, &as_made, &relaxations);
  const double kept = error(false, nullptr, nullptr);
  EXPECT_GE(relaxations, 1);
  EXPECT_LT(relaxed, 0.75 * kept) << relaxed << " m against " << kept << " m";
  EXPECT_LT(relaxed, 0.5);
  // The poses as made are those of the map without relaxation.
  {
    TopoSlamOptions options;
    options.relaxation.relax = false;
    TopoSlam slam(options);
    for (const PlaceEvent& e : events) slam.Process(e);
    ASSERT_EQ(slam.poses_as_made().size(), slam.map().size());
    for (std::size_t i = 0; i < slam.map().size(); ++i) {
      EXPECT_EQ(slam.poses_as_made()[i], slam.map().nodes()[i].pose);
    }
  }
  EXPECT_FALSE(as_made.empty());
}

// A place seen from `truth` with the odometry at `odometry`.
PlaceEvent EventAt(const Pose2D& truth, const Pose2D& odometry, double timestamp) {
  PlaceEvent e;
  e.timestamp = timestamp;
  e.odometry = odometry;
  e.scan = Scan(Hall(), truth);
  e.truth = TruthRecord{timestamp, truth, -1, -1};
  return e;
}

TEST(TopoSlamScans, ANewNodeIsPlacedWhereTheWallsSayNotWhereTheDriftSays) {
  // The robot drives 4 m along the hall; the odometry says 5 m. The second place is new (4 m from
  // the node), and 73 % of its scan fits the first node's (the rest: walls the first one did not
  // see), so the test re-frames from that overlap on.
  const Pose2D start{3.0, 2.5, 0.0};
  const std::vector<PlaceEvent> events{EventAt(start, Pose2D{}, 0.0),
                                       EventAt({7.0, 2.5, 0.0}, Pose2D{5.0, 0.0, 0.0}, 1.0)};
  const auto second_node_x = [&](const TopoSlamOptions& options) {
    const MappingRun run = Mapping(options, events);
    EXPECT_EQ(run.map.size(), 2u);
    return run.map.size() == 2 ? run.map.nodes()[1].pose.x : 0.0;
  };
  TopoSlamOptions off;
  off.localization.anchoring.reframe_overlap = 2.0;  // never
  EXPECT_NEAR(second_node_x(off), 5.0, 1e-9);        // the drift's word
  TopoSlamOptions on;
  on.localization.anchoring.reframe_overlap = 0.7;
  EXPECT_NEAR(second_node_x(on), 4.0, 0.15);  // the walls'
}

TEST(TopoSlamScans, LocalizesGloballyOnTheMapFromAnotherOdometryFrame) {
  const MappingRun mapped = Mapping(TopoSlamOptions(), Drive(1, 0.0, Pose2D{}));
  // A new session: its odometry starts elsewhere and turned, the map's poses mean nothing to it
  // until the robot anchors on a node.
  TopoSlamOptions localization;
  localization.mapping = false;
  TopoSlam robot(localization, mapped.map);
  std::vector<EventOutcome> trace;
  for (const PlaceEvent& e : Drive(1, 100.0, Pose2D{-40.0, 17.0, 2.0})) {
    trace.push_back(robot.Process(e));
  }
  // The map has a node every 3 m (an event every 1.5 m, one in two merged into the node before);
  // a node's position is the mean of its two visits, so an event between two nodes is up to
  // 2.25 m from the right one: 2.5 m is "at the right node".
  const auto ev =
      EvaluateSlam(robot.map(), trace, 2.5, localization.localization.gate.entropy_threshold);
  ASSERT_TRUE(ev.has_value());
  for (const EventOutcome& o : trace) EXPECT_FALSE(o.map_written);
  const MappedGroundEvaluation& g = ev->mapped_ground;
  ASSERT_TRUE(g.events_to_converge.has_value());
  EXPECT_LE(*g.events_to_converge, 5);
  ASSERT_TRUE(g.accuracy_after_convergence.has_value());
  EXPECT_GE(*g.accuracy_after_convergence, 0.9)
      << g.correct_after_convergence << " of " << g.events_after_convergence;
}

TEST(TopoSlamScans, ARobotCarriedOffDropsItsAnchorAndFindsItselfAgain) {
  const MappingRun mapped = Mapping(TopoSlamOptions(), Drive(1, 0.0, Pose2D{}));
  TopoSlamOptions localization;
  localization.mapping = false;
  TopoSlam robot(localization, mapped.map);
  const std::vector<PlaceEvent> lap = Drive(1, 100.0, Pose2D{-40.0, 17.0, 2.0});
  const std::size_t half = lap.size() / 2;
  // The first half of a lap: the robot finds itself and anchors on the map.
  for (std::size_t i = 0; i < half; ++i) robot.Process(lap[i]);
  // Then it is carried to the start of the lap while its odometry goes on as if it drove on:
  // where the anchor puts it, the map's walls are not the ones it sees.
  std::vector<EventOutcome> after;
  for (std::size_t i = 0; i < half; ++i) {
    PlaceEvent e = lap[i];
    e.timestamp = 200.0 + static_cast<double>(i);
    e.odometry = ComposePose(lap[half].odometry, RelativePose(lap[0].odometry, lap[i].odometry));
    after.push_back(robot.Process(e));
  }
  const auto ev =
      EvaluateSlam(robot.map(), after, 2.5, localization.localization.gate.entropy_threshold);
  ASSERT_TRUE(ev.has_value());
  const MappedGroundEvaluation& g = ev->mapped_ground;
  ASSERT_TRUE(g.events_to_converge.has_value()) << "never right again";
  EXPECT_LE(*g.events_to_converge, 10);
  ASSERT_TRUE(g.accuracy_after_convergence.has_value());
  EXPECT_GE(*g.accuracy_after_convergence, 0.8);
}

TEST(TopoSlamScans, OnALoadedMapTheNodeNearestWhereAFitPutsTheRobotGetsItsEvidence) {
  // Two nodes 1.5 m apart, made looking opposite ways: `behind` at x = 8.5 facing -x, `here` at
  // x = 10 facing +x. The robot then stands at `here`'s spot facing -x: its 180° view is mostly
  // `behind`'s (from 1.5 m further on), and hardly any of `here`'s.
  const Pose2D behind_pose{8.5, 2.5, M_PI}, here_pose{10.0, 2.5, 0.0};
  const MappingRun mapped = Mapping(TopoSlamOptions(), {EventAt(behind_pose, behind_pose, 0.0),
                                                        EventAt(here_pose, here_pose, 1.0)});
  ASSERT_EQ(mapped.map.size(), 2u);
  const int behind = 0, here = 1;
  const auto believed = [&](bool share) {
    TopoSlamOptions options;
    options.mapping = false;
    options.localization.scan_check.share_map_scan_fits = share;
    TopoSlam robot(options, mapped.map);
    // Another session: its odometry's frame is not the map's.
    return robot.Process(EventAt({10.0, 2.5, M_PI}, Pose2D{-3.0, 7.0, 1.0}, 10.0)).best_node;
  };
  EXPECT_EQ(believed(false), behind);  // its own fit: the view it shares best
  EXPECT_EQ(believed(true), here);     // that fit, at the node nearest where it puts the robot
}

}  // namespace
}  // namespace fp
