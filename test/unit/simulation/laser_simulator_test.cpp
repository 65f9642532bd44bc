// The simulated lasers against synthetic box worlds (issue 3, Tests).
#include "fp/simulation/laser_simulator.h"

#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>
#include <random>

#include "fp/test/box_worlds.h"

namespace fp {
namespace {

constexpr int kSide = test::kBoxSide;  // 5 m: inner faces at 0.05 m and 4.95 m

SimulatedLaserOptions NoiselessLaser(int rays) {
  SimulatedLaserOptions o;
  o.rays = rays;
  o.range_noise = 0.0;
  o.intensity_noise = 0.0;
  return o;
}

TEST(LaserSimulator, BoxRangesFromKnownPose) {
  const FloorplanWorld world = test::BoxWorld(kSide, WorldOptions{});
  std::mt19937 rng(3);
  const Pose2D robot{2.5, 2.0, 0.0};  // 2.45 m to east/west faces, 1.95 m south, 2.95 m north
  const auto front =
      SimulateScan(world, robot, Pose2D{}, "LASER_FRONT", NoiselessLaser(181), {}, rng);
  const auto rear =
      SimulateScan(world, robot, Pose2D{0, 0, M_PI}, "LASER_REAR", NoiselessLaser(181), {}, rng);
  ASSERT_EQ(front->getScanSize(), 181u);
  EXPECT_EQ(front->sensorLabel, "LASER_FRONT");
  EXPECT_FLOAT_EQ(front->aperture, static_cast<float>(M_PI));
  EXPECT_TRUE(front->rightToLeft);
  EXPECT_TRUE(front->hasIntensity());
  // rightToLeft: ray 0 looks right (south), ray 90 forward (east), ray 180 left (north).
  EXPECT_NEAR(front->getScanRange(0), 1.95, 1e-4);
  EXPECT_NEAR(front->getScanRange(90), 2.45, 1e-4);
  EXPECT_NEAR(front->getScanRange(180), 2.95, 1e-4);
  // Ray 45 at −45°: hits the south face first (1.95 / cos 45°).
  EXPECT_NEAR(front->getScanRange(45), 1.95 * std::sqrt(2.0), 1e-3);
  // Rear laser: ray 0 looks left of backward = north, ray 90 backward = west.
  EXPECT_NEAR(rear->getScanRange(0), 2.95, 1e-4);
  EXPECT_NEAR(rear->getScanRange(90), 2.45, 1e-4);
  EXPECT_NEAR(rear->getScanRange(180), 1.95, 1e-4);
  EXPECT_NEAR(std::fabs(rear->sensorPose.yaw()), M_PI, 1e-12);
  for (std::size_t i = 0; i < 181; ++i) EXPECT_TRUE(front->getScanRangeValidity(i));
}

TEST(LaserSimulator, MaxRangeAndDropoutsAreInvalid) {
  const FloorplanWorld world = test::BoxWorld(kSide, WorldOptions{});
  std::mt19937 rng(3);
  SimulatedLaserOptions o = NoiselessLaser(91);
  o.max_range = 2.0;  // only the south face (1.95 m) is within range straight to the right
  const auto scan = SimulateScan(world, Pose2D{2.5, 2.0, 0.0}, Pose2D{}, "L", o, {}, rng);
  EXPECT_TRUE(scan->getScanRangeValidity(0));
  EXPECT_FALSE(scan->getScanRangeValidity(45));
  o.max_range = 30.0;
  o.dropout_probability = 1.0;
  const auto dropped = SimulateScan(world, Pose2D{2.5, 2.0, 0.0}, Pose2D{}, "L", o, {}, rng);
  for (std::size_t i = 0; i < 91; ++i) EXPECT_FALSE(dropped->getScanRangeValidity(i));
}

TEST(LaserSimulator, IntensityHighExactlyOnReflectors) {
  WorldOptions wo;
  wo.reflector_probability = 1.0;  // one reflector on every wall stretch
  wo.stretch_max_length = 1.0;
  const FloorplanWorld world = test::BoxWorld(kSide, wo);
  ASSERT_GT(world.reflector_count(), 4u);
  std::mt19937 rng(5);
  SimulatedLaserOptions o = NoiselessLaser(721);
  const Pose2D robot{2.5, 2.5, 0.3};
  const auto scan = SimulateScan(world, robot, Pose2D{}, "L", o, {}, rng);
  int high = 0;
  for (int i = 0; i < o.rays; ++i) {
    const double a = robot.phi - 0.5 * M_PI + M_PI * i / (o.rays - 1);
    const bool reflector = world.IsReflector(world.CastRay(robot.x, robot.y, a, 30.0).cell);
    EXPECT_EQ(scan->getScanIntensity(i), reflector ? o.intensity_reflector : o.intensity_wall)
        << "ray " << i;
    high += reflector ? 1 : 0;
  }
  EXPECT_GT(high, 0);
}

}  // namespace
}  // namespace fp
