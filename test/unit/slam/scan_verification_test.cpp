#include "fp/slam/scan_verification.h"

#include <gtest/gtest.h>

#include <vector>

namespace fp {
namespace {

// An L-shaped room's walls seen from (x, 0), in the robot's frame.
PlaceScan LRoom(double x) {
  PlaceScan scan;
  for (int k = -30; k <= 30; ++k) scan.push_back({4.0 - x, 0.1 * k});  // the far wall
  for (int k = 0; k <= 40; ++k) scan.push_back({0.1 * k - x, 3.0});    // the left wall
  for (int k = 0; k <= 20; ++k) scan.push_back({0.1 * k - x, -3.0});   // part of the right
  return scan;
}

// Three nodes 2 m apart along a line, each with its scan; the event is at the first node.
struct ThreeNodes {
  TopoMap map;
  ScanVerifier verifier;
  explicit ThreeNodes(const ScanCheckOptions& options) : verifier(options, MotionModelOptions{}) {
    for (int i = 0; i < 3; ++i) {
      MapNode n;
      n.pose = {2.0 * i, 0.0, 0.0};
      n.scan = LRoom(2.0 * i);
      map.AddNode(n);
      verifier.AddNode(n.scan);
    }
  }
};

// Only the most probable node checked, no nearest nodes, no sharing of fits: every other node
// is one left unchecked.
ScanCheckOptions OnlyTheMostProbableChecked() {
  ScanCheckOptions options;
  options.scan_candidates = 1;
  options.scan_candidates_near = 0;
  options.share_map_scan_fits = false;
  return options;
}

TEST(ScanVerification, ANodeLeftUncheckedIsNotHereOnlyWhereTheOdometryPlacesIt) {
  const ScanCheckOptions options = OnlyTheMostProbableChecked();
  const PlaceScan event = LRoom(0.0);
  const std::vector<double> prior{0.5, 0.3, 0.2};
  const std::vector<char> aligned{1, 1, 1};
  for (const int first_comparable : {0, 3}) {
    ThreeNodes s(options);
    ScanCheckQuery q;
    q.scan = &event;
    q.map = &s.map;
    q.first_comparable_node = first_comparable;
    q.first_session_node = first_comparable;
    std::vector<double> ll(3, 0.0);
    const ScanVerifications checked = s.verifier.Verify(q, prior, aligned, ll);
    ASSERT_EQ(checked.size(), 1u);
    ASSERT_EQ(checked.begin()->first, 0u);
    EXPECT_GT(ll[0], 0.0);  // its walls fit: the robot is at node 0
    if (first_comparable == 0) {
      // This session's nodes: the ones not checked count as "not here".
      EXPECT_DOUBLE_EQ(ll[1], -options.scan_weight);
      EXPECT_DOUBLE_EQ(ll[2], -options.scan_weight);
    } else {
      // A loaded map before any anchor: nothing is known of them.
      EXPECT_DOUBLE_EQ(ll[1], 0.0);
      EXPECT_DOUBLE_EQ(ll[2], 0.0);
    }
  }
}

// After a long drive since the nodes were made, the odometry's guess may be places off: the
// nodes not checked within that drift of the guess may be the robot's place too (a corridor of
// look-alike doors), and are left neutral; one beyond it is still "not here".
TEST(ScanVerification, ANodeLeftUncheckedWithinALongDriftIsNotRuledOut) {
  const ScanCheckOptions options = OnlyTheMostProbableChecked();
  const MotionModelOptions motion;  // drift sigma = odometry_sigma + drift_per_metre · driven
  const PlaceScan event = LRoom(0.0);
  const std::vector<double> prior{0.5, 0.3, 0.2};
  const std::vector<char> aligned{1, 1, 1};
  for (const double driven : {0.0, 80.0}) {
    ThreeNodes s(options);
    ScanCheckQuery q;
    q.scan = &event;
    q.map = &s.map;
    q.driven = driven;  // every node made at 0 m
    std::vector<double> ll(3, 0.0);
    s.verifier.Verify(q, prior, aligned, ll);
    EXPECT_GT(ll[0], 0.0);
    const double drift = motion.odometry_sigma + motion.drift_per_metre * driven;
    SCOPED_TRACE("drift sigma " + std::to_string(drift) + " m");
    if (drift < 2.0 * options.scan_place_radius) {
      EXPECT_DOUBLE_EQ(ll[1], -options.scan_weight);
      EXPECT_DOUBLE_EQ(ll[2], -options.scan_weight);
    } else {
      // 1.7 m: node 1, 2 m from the guess, is within two drift sigmas of it; node 2, 4 m, is not.
      EXPECT_DOUBLE_EQ(ll[1], 0.0);
      EXPECT_DOUBLE_EQ(ll[2], -options.scan_weight);
    }
  }
}

TEST(ScanVerification, CountsItsAlignments) {
  ScanCheckOptions options;
  options.scan_candidates = 2;
  options.scan_candidates_near = 0;
  ThreeNodes s(options);
  const PlaceScan event = LRoom(0.0);
  ScanCheckQuery q;
  q.scan = &event;
  q.map = &s.map;
  // The most probable from the drive (node 0) and from the drive and the fingerprint (node 1).
  std::vector<double> ll{0.0, 5.0, 0.0};
  s.verifier.Verify(q, {0.5, 0.3, 0.2}, {1, 1, 1}, ll);
  // Each of this session's, aligned once from the odometry's guess (the drift is smaller than a
  // place: no more seeds).
  EXPECT_EQ(s.verifier.alignments(), 2u);
}

}  // namespace
}  // namespace fp
