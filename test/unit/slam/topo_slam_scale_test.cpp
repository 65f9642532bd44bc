// The work of one tracking event must not grow with the map (topo_slam.h, "At scale"): counted
// in exact fingerprint alignments and scan checks, deterministic counters, not times.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fp/slam/topo_slam.h"
#include "fp/test/extracted_like_fingerprints.h"

namespace fp {
namespace {

constexpr double kSpacing = 1.5;  // metres between nodes: topo-slam's travel_distance
constexpr int kRow = 100;         // nodes per row of the serpentine path

Pose2D PathPose(int i) {
  const int row = i / kRow, col = i % kRow;
  const int x = row % 2 == 0 ? col : kRow - 1 - col;
  return {kSpacing * x, 3.0 * kSpacing * row, 0.0};
}

// A wall pattern seen from node i: two walls 1.5 m to either side with a doorway whose place
// along the corridor depends on i, in the robot's frame.
PlaceScan ScanAt(int i) {
  PlaceScan scan;
  const double door = 0.5 * ((i * 7) % 5) - 1.0;
  for (int k = -20; k <= 20; ++k) {
    const double x = 0.25 * k;
    if (std::abs(x - door) > 0.4) scan.push_back({x, 1.5});
    scan.push_back({x, -1.5});
  }
  return scan;
}

struct Work {
  double alignments_per_event = 0.0;   ///< exact fingerprint alignments
  double searched_per_event = 0.0;     ///< nodes a whole-map search looked at
  double scan_checks_per_event = 0.0;  ///< ICP alignments
};

// A map of `nodes` made by another session, with scans on the first `scanned` nodes, and a
// robot that tracks along it from node 0: the work per event of events 5..34.
Work TrackingWork(int nodes, int scanned) {
  std::mt19937 rng(7 + nodes);
  const std::vector<Fingerprint> fps = test::MapLikeFingerprints(rng, nodes, true);
  TopoMap map;
  for (int i = 0; i < nodes; ++i) {
    MapNode n;
    n.fingerprint = PackedFingerprint(fps[static_cast<std::size_t>(i)]);
    n.pose = PathPose(i);
    n.driven_m = kSpacing * i;
    if (i < scanned) n.scan = ScanAt(i);
    map.AddNode(std::move(n));
    if (i > 0) map.AddTraversal(i - 1, i, RelativePose(PathPose(i - 1), PathPose(i)));
  }
  TopoSlamOptions options;
  options.mapping = false;
  TopoSlam slam(options, map);
  std::mt19937 observe(11);
  const auto event = [&](int i) {
    PlaceEvent e;
    e.timestamp = i;
    e.odometry = PathPose(i);
    e.fingerprint = test::ObserveExtractedLike(observe, fps[static_cast<std::size_t>(i)], false);
    if (scanned > 0) e.scan = ScanAt(i);
    return e;
  };
  for (int i = 0; i < 5; ++i) slam.Process(event(i));
  const std::uint64_t aligned = slam.fingerprint_alignments(), checked = slam.scan_alignments();
  const std::uint64_t searched = slam.searched_nodes();
  constexpr int kEvents = 30;
  for (int i = 5; i < 5 + kEvents; ++i) slam.Process(event(i));
  return {static_cast<double>(slam.fingerprint_alignments() - aligned) / kEvents,
          static_cast<double>(slam.searched_nodes() - searched) / kEvents,
          static_cast<double>(slam.scan_alignments() - checked) / kEvents};
}

TEST(TopoSlamScale, ATrackingEventsWorkDoesNotGrowWithTheMap) {
  // Without scans the robot tracks on fingerprints alone and is often unsure, as on a map of
  // one-laser places; it must not search the whole map then (it is not lost: the nodes it tracks
  // explain the events better than an average place does).
  const Work small = TrackingWork(10000, 0);
  const Work large = TrackingWork(100000, 0);
  // The event aligns the nodes its motion reaches, the new-place sample and the nearest ones: a
  // few hundred at most, whatever the map's size; a search of the map aligns thousands.
  EXPECT_GT(large.alignments_per_event, 0.0);
  EXPECT_LT(large.alignments_per_event, 300.0);
  EXPECT_LE(large.alignments_per_event, 1.5 * small.alignments_per_event + 10.0);
  // Nor does it search the whole map, whose work grows with the map's size.
  EXPECT_LE(large.searched_per_event, small.searched_per_event + 10.0);
  EXPECT_LT(large.searched_per_event, 1000.0);
}

TEST(TopoSlamScale, TheScanCheckOfATrackingEventIsBoundedByItsCandidates) {
  const Work small = TrackingWork(10000, 100);
  const Work large = TrackingWork(100000, 100);
  // 8 + 2 candidates by default, each one ICP, a few more seeds where the drift may exceed a
  // place: not the map.
  EXPECT_GT(large.scan_checks_per_event, 0.0);
  EXPECT_LE(large.scan_checks_per_event, 60.0);
  EXPECT_LE(large.scan_checks_per_event, small.scan_checks_per_event + 5.0);
  EXPECT_LT(large.alignments_per_event, 300.0);
}

}  // namespace
}  // namespace fp
