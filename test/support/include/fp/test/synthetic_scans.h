// Laser scans of synthetic rooms, computed exactly: for the extraction tests and benchmarks.
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "fp/common/pose.h"

namespace fp::test {

/// An axis-aligned rectangular room [0, w] × [0, h]; the robot at (rx, ry) heading rphi.
struct Room {
  double w = 6.0, h = 4.0;
  double rx = 2.0, ry = 1.5, rphi = 0.3;
};

/// Distance from (x, y) (inside the room) along angle a to the first wall.
double CastInRoom(const Room& room, double x, double y, double a);

/// A scan of the room from a laser at (sx, sy, syaw) on the robot: `rays` rays evenly over
/// `aperture`, right to left or left to right; ranges up to 30 m.
std::shared_ptr<const mrpt::obs::CObservation2DRangeScan> RoomScan(const Room& room, double sx,
                                                                   double sy, double syaw,
                                                                   std::size_t rays,
                                                                   double aperture,
                                                                   bool right_to_left);

/// A full-turn scan (720 rays over 2π less one step) of the room [0, w] × [0, h] from a laser at
/// the centre of a robot at (rx, ry) heading 0; the rays' angles follow the scan's stored (float)
/// aperture, as the extractor reads them.
mrpt::obs::CObservation2DRangeScan::Ptr FullTurnRoomScan(double w, double h, double rx, double ry);

/// A 180° scan (361 rays) of an 8 m × 5 m room with a round pillar (radius 0.3 m at (5, 3)), from
/// a laser at (sx, 0) facing syaw on a robot at (3, 2) heading 0, with a deterministic range
/// noise of ±1 cm.
std::shared_ptr<const mrpt::obs::CObservation2DRangeScan> PillarRoomScan(double sx, double syaw);

/// A straight wall from (x0, y0) to (x1, y1) (world frame, metres): rooms of any shape, for the
/// scan matching tests, whose rectangles would let ICP slide along a symmetry.
struct Wall {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

/// The walls of the closed polygon through `corners` (in order; the last joins the first).
std::vector<Wall> PolygonWalls(const std::vector<std::pair<double, double>>& corners);

/// Distance from (x, y) along angle a to the nearest wall; infinity when no wall is hit.
double CastAmongWalls(const std::vector<Wall>& walls, double x, double y, double a);

/// A scan from a laser at the centre of a robot at `pose` (world frame), facing ahead: `rays`
/// rays evenly over `aperture`, right to left, ranges up to 30 m (beyond: no return). The rays'
/// angles follow the scan's stored (float) aperture, as MergeScans reads them.
std::shared_ptr<const mrpt::obs::CObservation2DRangeScan> WallsScan(const std::vector<Wall>& walls,
                                                                    const Pose2D& pose,
                                                                    std::size_t rays,
                                                                    double aperture);

}  // namespace fp::test
