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

// The points of Scan(walls) that a 180° laser at the robot's origin, looking ahead, sees.
std::vector<ScanPoint> FrontHalf(const std::vector<ScanPoint>& all) {
  std::vector<ScanPoint> front;
  for (const ScanPoint& p : all) {
    if (p.x >= -1e-9) front.push_back(p);
  }
  return front;
}

// One 180° laser looking ahead: its field of view, the circle's front half.
LaserView FrontLaser() {
  LaserView v;
  v.arcs = {{WrapBearing(-M_PI / 2), M_PI}};
  return v;
}

// With one 180° laser the back half is not seen: read as no return, it would make every place an
// open room. What the front half tells is told; the rest is "unknown".
TEST(PlaceTopology, AHalfViewTellsACorridorAndARoomAndOtherwiseSaysUnknown) {
  const PlaceTopologyOptions o;
  // Along a corridor 2 m wide: its walls on both sides, open ahead.
  const std::vector<Wall> corridor = {{-20, 1, 20, 1}, {-20, -1, 20, -1}};
  EXPECT_EQ(DescribePlace(FrontHalf(Scan(corridor)), o, FrontLaser()).type, PlaceType::kCorridor);
  // Across it (turned a quarter): a wall ahead, the corridor open to both sides.
  const std::vector<Wall> across = {{1, -20, 1, 20}, {-1, -20, -1, 20}};
  EXPECT_EQ(DescribePlace(FrontHalf(Scan(across)), o, FrontLaser()).type, PlaceType::kCorridor);
  // A 12 m x 10 m hall, the robot in its middle: open space ahead.
  const std::vector<Wall> hall = {{6, -5, 6, 5}, {-6, -5, -6, 5}, {-6, -5, 6, -5}, {-6, 5, 6, 5}};
  EXPECT_EQ(DescribePlace(FrontHalf(Scan(hall)), o, FrontLaser()).type, PlaceType::kRoom);
  // At an L (a wall ahead, open to the left): an L if behind is where the robot came from, a T
  // if the corridor goes on behind it. Not told.
  const std::vector<Wall> l = {{-20, -1, 1, -1}, {1, -1, 1, 20}, {-20, 1, -1, 1}, {-1, 1, -1, 20}};
  EXPECT_EQ(DescribePlace(FrontHalf(Scan(l)), o, FrontLaser()).type, PlaceType::kUnknown);
  // The whole circle seen is the 360° rule, whatever the view says.
  EXPECT_EQ(DescribePlace(Scan(l), o, LaserView()).type, PlaceType::kLIntersection);
  LaserView both = FrontLaser();
  both.arcs.push_back({M_PI / 2, M_PI});  // a rear laser
  EXPECT_EQ(DescribePlace(Scan(l), o, both).type, PlaceType::kLIntersection);
  // The same corridor read as seen all around: the unseen half is open space, a room.
  EXPECT_EQ(DescribePlace(FrontHalf(Scan(corridor)), o).type, PlaceType::kRoom);
}

// A laser ahead of the robot's origin sees the walls beside it at less than ±90° from the origin:
// the view is taken from the laser.
TEST(PlaceTopology, AHalfViewIsTakenFromTheLaser) {
  const std::vector<Wall> corridor = {{-20, 1, 20, 1}, {-20, -1, 20, -1}};
  std::vector<ScanPoint> seen;
  for (const ScanPoint& p : FrontHalf(Scan(corridor))) seen.push_back({p.x + 0.8, p.y});
  LaserView laser = FrontLaser();
  laser.x = 0.8;
  EXPECT_EQ(DescribePlace(seen, PlaceTopologyOptions(), laser).type, PlaceType::kCorridor);
}

TEST(PlaceTopology, TooFewPointsIsUnknown) {
  EXPECT_EQ(DescribePlace({{1, 0}, {0, 1}}, PlaceTopologyOptions()).type, PlaceType::kUnknown);
}

}  // namespace
}  // namespace fp
