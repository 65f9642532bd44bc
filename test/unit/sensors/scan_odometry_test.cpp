// ScanOdometry: a robot drives a known path through an L-shaped room with a 180° laser, and its
// wheel odometry is biased (5 % too long, a heading drift per step) as real wheels are; the
// scan-refined poses must stay near the truth, and the surroundings must put what earlier frames
// saw where it is relative to the robot now.
#include "fp/sensors/scan_odometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "fp/test/synthetic_scans.h"

namespace fp {
namespace {

using test::Wall;

std::vector<Wall> LRoom() {
  return test::PolygonWalls(
      {{0, 0}, {7, 0}, {7, 3}, {5.5, 3}, {5.5, 3.6}, {4, 3.6}, {4, 6}, {0, 6}});
}

// The true path, a pose every 0.1 m: 1.2 m east along the lower arm, a left quarter turn of
// radius 0.8 m, then 3 m north up the upper arm (the start's walls out of the laser's view).
std::vector<Pose2D> TruePath() {
  std::vector<Pose2D> path;
  for (int i = 0; i <= 12; ++i) path.push_back({0.8 + 0.1 * i, 1.2, 0.0});
  for (int i = 1; i <= 12; ++i) {
    const double a = (M_PI / 2) * i / 12;  // 12 steps of 0.105 m
    path.push_back({2.0 + 0.8 * std::sin(a), 2.0 - 0.8 * std::cos(a), a});
  }
  for (int i = 1; i <= 30; ++i) path.push_back({2.8, 2.0 + 0.1 * i, M_PI / 2});
  return path;
}

// Wheel odometry of `truth`: each step 5 % too long and turned 0.01 rad more to the left.
std::vector<Pose2D> BiasedWheels(const std::vector<Pose2D>& truth) {
  std::vector<Pose2D> wheels{truth.front()};
  for (std::size_t k = 1; k < truth.size(); ++k) {
    Pose2D step = RelativePose(truth[k - 1], truth[k]);
    step.x *= 1.05;
    step.y *= 1.05;
    step.phi += 0.01;
    wheels.push_back(ComposePose(wheels.back(), step));
  }
  return wheels;
}

SensorFrame Frame(std::size_t index, const Pose2D& truth, std::optional<Pose2D> odometry) {
  SensorFrame f;
  f.index = index;
  f.scans.push_back(test::WallsScan(LRoom(), truth, 361, M_PI));
  f.odometry = odometry;
  return f;
}

double Distance(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// Distance from (x, y) to the nearest wall.
double ToNearestWall(const std::vector<Wall>& walls, double x, double y) {
  double best = 1e9;
  for (const Wall& w : walls) {
    const double ex = w.x1 - w.x0, ey = w.y1 - w.y0;
    const double t =
        std::clamp(((x - w.x0) * ex + (y - w.y0) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, std::hypot(x - w.x0 - t * ex, y - w.y0 - t * ey));
  }
  return best;
}

TEST(ScanOdometry, EndsMuchCloserToTheTruthThanBiasedWheels) {
  const std::vector<Pose2D> truth = TruePath();
  const std::vector<Pose2D> wheels = BiasedWheels(truth);
  ScanOdometry odometry{ScanOdometryOptions(), LaserOptions()};
  Pose2D refined;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    refined = odometry.Update(Frame(k, truth[k], wheels[k]));
  }
  const double wheel_error = Distance(wheels.back(), truth.back());
  const double scan_error = Distance(refined, truth.back());
  ASSERT_GT(wheel_error, 0.5);  // the bias must matter for the comparison to say anything
  EXPECT_LT(scan_error, wheel_error / 3);
  EXPECT_LT(scan_error, 0.1);
  EXPECT_NEAR(std::remainder(refined.phi - truth.back().phi, 2 * M_PI), 0.0, 0.03);
  EXPECT_EQ(odometry.untrusted_frames(), 0);
}

// Wheels that never move (odometry fields all zeros): the drive is the scans' alone, each
// aligned from the motion the last alignment found, and wheels_still() says so once the scans
// have moved the robot 1 m. Wheels that move are never "still".
TEST(ScanOdometry, WheelsThatNeverMoveLeaveTheDriveToTheScans) {
  const std::vector<Pose2D> truth = TruePath();
  ScanOdometry still{ScanOdometryOptions(), LaserOptions()};
  ScanOdometry moving{ScanOdometryOptions(), LaserOptions()};
  Pose2D refined;
  bool still_early = false;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    refined = still.Update(Frame(k, truth[k], truth.front()));
    if (k == 5) still_early = still.wheels_still();  // 0.5 m from the start
    moving.Update(Frame(k, truth[k], truth[k]));
    EXPECT_FALSE(moving.wheels_still()) << k;
  }
  EXPECT_FALSE(still_early);
  EXPECT_TRUE(still.wheels_still());
  // Without wheels the path is found again from the scans: it ends near the truth, not at the
  // start (where the wheels say the robot still is, 3.8 m off).
  EXPECT_LT(Distance(refined, truth.back()), 0.3);
  EXPECT_NEAR(std::remainder(refined.phi - truth.back().phi, 2 * M_PI), 0.0, 0.1);
}

// Disabled, the poses are the wheel readings themselves: the scans (which would pull the pose
// towards the truth) change nothing, and re-composing each wheel step was off by an ulp on 10 of
// these 55 frames (and would add up over a long log).
TEST(ScanOdometry, DisabledReturnsTheWheelOdometryBitForBit) {
  const std::vector<Pose2D> truth = TruePath();
  const std::vector<Pose2D> wheels = BiasedWheels(truth);
  ScanOdometryOptions options;
  options.enabled = false;
  ScanOdometry odometry{options, LaserOptions()};
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Pose2D p = odometry.Update(Frame(k, truth[k], wheels[k]));
    EXPECT_EQ(p, wheels[k]) << "frame " << k << ": off by (" << p.x - wheels[k].x << ", "
                            << p.y - wheels[k].y << ", " << p.phi - wheels[k].phi << ")";
  }
}

TEST(ScanOdometry, FramesWithoutOdometryKeepThePose) {
  const std::vector<Pose2D> truth = TruePath();
  ScanOdometry odometry{ScanOdometryOptions(), LaserOptions()};
  // Before any odometry the pose is the origin, whatever the scans show.
  EXPECT_EQ(odometry.Update(Frame(0, truth[0], std::nullopt)), Pose2D{});
  Pose2D last;
  for (std::size_t k = 1; k < 6; ++k) last = odometry.Update(Frame(k, truth[k], truth[k]));
  // Scans of other places (as in a places-mode rawlog), without odometry: nothing moves.
  for (std::size_t k = 6; k < 10; ++k) {
    EXPECT_EQ(odometry.Update(Frame(k, truth[20 + k], std::nullopt)), last) << "frame " << k;
    EXPECT_FALSE(odometry.last_scan().empty());
  }
  // Odometry again: the wheel step from its last reading, not an ICP fit against the unrelated
  // scan just seen (which would pull the pose towards place 29).
  const Pose2D back = odometry.Update(Frame(10, truth[10], truth[10]));
  EXPECT_LT(Distance(back, truth[10]), 0.02);
}

TEST(ScanOdometry, SurroundingsHoldEarlierFramesWallsWhereTheyAre) {
  const std::vector<Pose2D> truth = TruePath();
  const std::vector<Pose2D> wheels = BiasedWheels(truth);
  const auto walls = LRoom();
  ScanOdometryOptions options;
  ScanOdometry odometry{options, LaserOptions()};
  for (std::size_t k = 0; k < truth.size(); ++k) odometry.Update(Frame(k, truth[k], wheels[k]));
  const PlaceScan around = odometry.Surroundings();
  EXPECT_GT(around.size(), odometry.last_scan().size());
  const Pose2D& here = truth.back();
  const double c = std::cos(here.phi), s = std::sin(here.phi);
  int south_wall = 0;  // points of the wall y = 0, behind the last frame's laser
  std::set<std::pair<long long, long long>> cells;
  for (const ScanPoint& p : around) {
    const double x = here.x + c * p.x - s * p.y, y = here.y + s * p.x + c * p.y;
    EXPECT_LT(ToNearestWall(walls, x, y), 0.1) << "point at (" << x << ", " << y << ")";
    if (std::abs(y) < 0.1 && x > 0.5 && x < 6.5) ++south_wall;
    const bool fresh =
        cells
            .emplace(static_cast<long long>(std::floor(p.x / options.surroundings_cell_m)),
                     static_cast<long long>(std::floor(p.y / options.surroundings_cell_m)))
            .second;
    EXPECT_TRUE(fresh) << "two points in the cell of (" << p.x << ", " << p.y << ")";
  }
  for (const LaserPoint& p : odometry.last_scan()) EXPECT_GT(here.y + s * p.x + c * p.y, 1.0);
  EXPECT_GT(south_wall, 50);
}

TEST(ScanOdometry, SurroundingsForgetFramesBeyondTheirDistance) {
  const std::vector<Pose2D> truth = TruePath();
  ScanOdometryOptions options;
  options.surroundings_m = 1.0;
  ScanOdometry odometry{options, LaserOptions()};
  for (std::size_t k = 0; k < truth.size(); ++k) odometry.Update(Frame(k, truth[k], truth[k]));
  // The last metre was driven north in the upper arm, whose lasers never saw the south wall.
  const Pose2D& here = truth.back();
  const double c = std::cos(here.phi), s = std::sin(here.phi);
  for (const ScanPoint& p : odometry.Surroundings()) {
    EXPECT_GT(here.y + s * p.x + c * p.y, 1.0) << "a point of the south wall is still there";
  }
}

// A corridor 2 m wide and 24 m long with a door recess every 4 m on alternate sides, driven
// 6 m along its middle in steps of 3 cm (a robot logging at 10–40 Hz).
std::vector<Wall> DoorCorridor() {
  std::vector<std::pair<double, double>> corners{{0, 0}};
  for (double x = 2; x < 24; x += 8) {  // recesses 1 m wide, 0.5 m deep, below then above
    corners.insert(corners.end(), {{x, 0}, {x, -0.5}, {x + 1, -0.5}, {x + 1, 0}});
  }
  corners.insert(corners.end(), {{24, 0}, {24, 2}});
  for (double x = 23; x > 0; x -= 8) {
    corners.insert(corners.end(), {{x, 2}, {x, 2.5}, {x - 1, 2.5}, {x - 1, 2}});
  }
  corners.push_back({0, 2});
  return test::PolygonWalls(corners);
}

// How far the odometry ends from the truth after the corridor drive, with wheels 5 % long.
double CorridorDriveError(const ScanOdometryOptions& options) {
  const std::vector<Wall> walls = DoorCorridor();
  std::vector<Pose2D> truth;
  for (int i = 0; i <= 200; ++i) truth.push_back({1.0 + 0.03 * i, 1.0, 0.0});
  const std::vector<Pose2D> wheels = BiasedWheels(truth);
  ScanOdometry odometry{options, LaserOptions()};
  Pose2D refined;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    SensorFrame f;
    f.index = k;
    f.scans.push_back(test::WallsScan(walls, truth[k], 361, M_PI));
    f.odometry = wheels[k];
    refined = odometry.Update(f);
  }
  return Distance(refined, truth.back());
}

// Aligned frame to frame, steps much smaller than the points' spacing draw point-to-point ICP
// towards no motion, and the shortfall adds up; against keyframes (the default) it does not.
TEST(ScanOdometry, SmallStepsAlignedWithKeyframesDoNotShortenTheDrive) {
  ScanOdometryOptions frame_to_frame;
  frame_to_frame.keyframe_distance_m = 0.0;
  frame_to_frame.keyframe_angle_deg = 0.0;
  const double keyframes = CorridorDriveError(ScanOdometryOptions());
  const double frames = CorridorDriveError(frame_to_frame);
  std::printf("corridor drive of 6 m: %.3f m off with keyframes, %.3f m frame to frame\n",
              keyframes, frames);
  EXPECT_LT(keyframes, 0.1);
  EXPECT_LT(keyframes, frames / 3);
}

}  // namespace
}  // namespace fp
