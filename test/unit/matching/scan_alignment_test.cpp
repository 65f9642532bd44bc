// ScanAligner: ICP of two places' points recovers where one robot stands relative to the other,
// and its overlap tells a revisit of the same room from a scan of another one (topo-slam's scan
// verification weighs exactly these two numbers).
#include "fp/matching/scan_alignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "fp/test/synthetic_scans.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;

using test::Wall;

// An L-shaped room with a bay: no symmetry along which ICP could slide or turn.
std::vector<Wall> LRoom() {
  return test::PolygonWalls(
      {{0, 0}, {7, 0}, {7, 3}, {5.5, 3}, {5.5, 3.6}, {4, 3.6}, {4, 6}, {0, 6}});
}

// A plain 5 m × 4 m room: another place.
std::vector<Wall> OtherRoom() {
  return test::PolygonWalls({{0, 0}, {5, 0}, {5, 4}, {0, 4}});
}

// The walls' points every 2 cm that `pose` sees (no other wall in between), in its robot frame.
PlaceScan Seen(const std::vector<Wall>& walls, const Pose2D& pose) {
  PlaceScan out;
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  for (const Wall& w : walls) {
    const double length = std::hypot(w.x1 - w.x0, w.y1 - w.y0);
    const int n = static_cast<int>(length / 0.02);
    for (int i = 0; i <= n; ++i) {
      const double f = static_cast<double>(i) / n;
      const double x = w.x0 + f * (w.x1 - w.x0), y = w.y0 + f * (w.y1 - w.y0);
      const double dx = x - pose.x, dy = y - pose.y, d = std::hypot(dx, dy);
      if (test::CastAmongWalls(walls, pose.x, pose.y, std::atan2(dy, dx)) < d - 1e-6) continue;
      out.push_back({c * dx + s * dy, -s * dx + c * dy});
    }
  }
  return out;
}

const Pose2D kReference{2.0, 1.5, 0.2};
const Pose2D kOffset{0.4, 0.1, 8 * kDeg};  // the query robot in the reference robot's frame

TEST(ScanAligner, RecoversAKnownOffsetFromNearbyGuesses) {
  const auto room = LRoom();
  const PlaceScan reference = Seen(room, kReference);
  const PlaceScan query = Seen(room, ComposePose(kReference, kOffset));
  ASSERT_GT(reference.size(), 500u);
  ASSERT_GT(query.size(), 500u);
  const PreparedScan ref(reference), q(query);
  EXPECT_FALSE(ref.empty());
  const ScanAligner aligner;
  // Guesses up to 0.3 m and a few degrees off, and the robot's own spot (0.41 m, 8° off).
  for (const Pose2D& guess : {kOffset, Pose2D{0.6, 0.3, 5 * kDeg}, Pose2D{0.2, -0.1, 11 * kDeg},
                              Pose2D{0.65, -0.05, 8 * kDeg}, Pose2D{0.0, 0.0, 0.0}}) {
    const ScanAlignment a = aligner.Align(ref, q, guess);
    EXPECT_NEAR(a.pose.x, kOffset.x, 0.03) << "guess " << guess.x << " " << guess.y;
    EXPECT_NEAR(a.pose.y, kOffset.y, 0.03) << "guess " << guess.x << " " << guess.y;
    EXPECT_NEAR(a.pose.phi, kOffset.phi, 1 * kDeg) << "guess " << guess.x << " " << guess.y;
    EXPECT_GT(a.overlap, 0.9) << "guess " << guess.x << " " << guess.y;
  }
}

TEST(ScanAligner, AnotherRoomOverlapsClearlyLess) {
  const PreparedScan ref(Seen(LRoom(), kReference));
  const PreparedScan same(Seen(LRoom(), ComposePose(kReference, kOffset)));
  // The other room seen from about the same spot: its near walls partly fit, the rest not.
  const PreparedScan other(Seen(OtherRoom(), ComposePose(kReference, kOffset)));
  const ScanAligner aligner;
  const double revisit = aligner.Align(ref, same, kOffset).overlap;
  const double elsewhere = aligner.Align(ref, other, kOffset).overlap;
  EXPECT_GT(revisit, 0.9);
  EXPECT_LT(elsewhere, 0.7);
  EXPECT_GT(revisit - elsewhere, 0.25);
}

TEST(ScanAligner, AnEmptyScanHasNoOverlapAndKeepsTheGuess) {
  const PreparedScan full(Seen(LRoom(), kReference));
  const PreparedScan none(PlaceScan{});
  EXPECT_TRUE(none.empty());
  const ScanAligner aligner;
  const Pose2D guess{0.3, -0.2, 0.1};
  for (const auto& [ref, q] : {std::pair<const PreparedScan*, const PreparedScan*>{&none, &full},
                               {&full, &none},
                               {&none, &none}}) {
    const ScanAlignment a = aligner.Align(*ref, *q, guess);
    EXPECT_EQ(a.overlap, 0.0);
    EXPECT_EQ(a.pose, guess);
  }
}

}  // namespace
}  // namespace fp
