#include "fp/sensors/place_topology.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace fp {
namespace {

struct Wall {
  double x0, y0, x1, y1;
};

// A 360° scan of 720 rays from the origin against wall segments (no return beyond 8 m).
std::vector<ScanPoint> Scan(const std::vector<Wall>& walls) {
  std::vector<ScanPoint> pts;
  for (int k = 0; k < 720; ++k) {
    const double a = 2 * M_PI * k / 720;
    const double dx = std::cos(a), dy = std::sin(a);
    double best = std::numeric_limits<double>::infinity();
    for (const Wall& w : walls) {
      const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
      const double den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-12) continue;
      const double t = (w.x0 * ey - w.y0 * ex) / den;  // along the ray
      const double s = (w.x0 * dy - w.y0 * dx) / den;  // along the wall
      if (t > 0 && s >= 0 && s <= 1) best = std::min(best, t);
    }
    if (best <= 8.0) pts.push_back({best * dx, best * dy});
  }
  return pts;
}

TEST(PlaceTopology, Corridor) {
  const auto d = DescribePlace(Scan({{-20, 1, 20, 1}, {-20, -1, 20, -1}}), PlaceTopologyOptions());
  EXPECT_EQ(d.type, PlaceType::kCorridor);
  EXPECT_TRUE(d.doors.empty());
}

TEST(PlaceTopology, LTAndCrossIntersections) {
  // Corridors 2 m wide meeting at the origin.
  const std::vector<Wall> l = {{-1, -1, -1, 20}, {-1, -1, 20, -1}, {1, 1, 1, 20}, {1, 1, 20, 1}};
  EXPECT_EQ(DescribePlace(Scan(l), PlaceTopologyOptions()).type, PlaceType::kLIntersection);
  const std::vector<Wall> t = {
      {-20, -1, 20, -1}, {-20, 1, -1, 1}, {1, 1, 20, 1}, {-1, 1, -1, 20}, {1, 1, 1, 20}};
  EXPECT_EQ(DescribePlace(Scan(t), PlaceTopologyOptions()).type, PlaceType::kTIntersection);
  const std::vector<Wall> plus = {{-20, 1, -1, 1},   {1, 1, 20, 1},   {-20, -1, -1, -1},
                                  {1, -1, 20, -1},   {-1, 1, -1, 20}, {1, 1, 1, 20},
                                  {-1, -1, -1, -20}, {1, -1, 1, -20}};
  EXPECT_EQ(DescribePlace(Scan(plus), PlaceTopologyOptions()).type, PlaceType::kCrossIntersection);
}

TEST(PlaceTopology, RoomWithAnOpenDoorInFrontAndAPartlyOpenOneOnTheLeft) {
  // A 6 m × 5 m room around the origin; a 0.9 m doorway in the front wall (x = 3) leads to a
  // corridor 5 m beyond; a 0.45 m gap in the left wall (y = 2.5).
  const std::vector<Wall> room = {
      {3, -2.5, 3, -0.45},    {3, 0.45, 3, 2.5},     // front wall with the doorway
      {8, -5, 8, 5},                                 // what is seen through it
      {-3, -2.5, -3, 2.5},                           // back wall
      {-3, -2.5, 3, -2.5},                           // right wall
      {-3, 2.5, -0.225, 2.5}, {0.225, 2.5, 3, 2.5},  // left wall with a narrow gap
      {-5, 6, 5, 6}};                                // beyond the left gap
  const auto d = DescribePlace(Scan(room), PlaceTopologyOptions());
  EXPECT_EQ(d.type, PlaceType::kRoom);
  ASSERT_EQ(d.doors.size(), 2u) << FormatDoors(d.doors);
  bool front_open = false, left_partly = false;
  for (const Door& door : d.doors) {
    front_open |= door.state == DoorState::kOpen && door.direction == Direction::kFront;
    left_partly |=
        (door.state == DoorState::kPartlyOpenLeft || door.state == DoorState::kPartlyOpenRight) &&
        door.direction == Direction::kLeft;
  }
  EXPECT_TRUE(front_open) << FormatDoors(d.doors);
  EXPECT_TRUE(left_partly) << FormatDoors(d.doors);
}

TEST(PlaceTopology, TooFewPointsIsUnknown) {
  EXPECT_EQ(DescribePlace({{1, 0}, {0, 1}}, PlaceTopologyOptions()).type, PlaceType::kUnknown);
}

}  // namespace
}  // namespace fp
