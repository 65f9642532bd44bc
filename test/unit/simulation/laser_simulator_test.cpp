// Simulated lasers and panorama against synthetic box worlds (issue 3, Tests).
#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <array>
#include <cmath>
#include <random>

#include "fp/sensors/panorama_geometry.h"
#include "fp/simulation/colour.h"
#include "fp/simulation/laser_simulator.h"
#include "fp/simulation/omni_camera.h"
#include "fp/simulation/panorama_renderer.h"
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
  const Pose2 robot{2.5, 2.0, 0.0};  // 2.45 m to east/west faces, 1.95 m south, 2.95 m north
  const auto front =
      SimulateScan(world, robot, Pose2{}, "LASER_FRONT", NoiselessLaser(181), {}, rng);
  const auto rear =
      SimulateScan(world, robot, Pose2{0, 0, M_PI}, "LASER_REAR", NoiselessLaser(181), {}, rng);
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
  const auto scan = SimulateScan(world, Pose2{2.5, 2.0, 0.0}, Pose2{}, "L", o, {}, rng);
  EXPECT_TRUE(scan->getScanRangeValidity(0));
  EXPECT_FALSE(scan->getScanRangeValidity(45));
  o.max_range = 30.0;
  o.dropout_probability = 1.0;
  const auto dropped = SimulateScan(world, Pose2{2.5, 2.0, 0.0}, Pose2{}, "L", o, {}, rng);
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
  const Pose2 robot{2.5, 2.5, 0.3};
  const auto scan = SimulateScan(world, robot, Pose2{}, "L", o, {}, rng);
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

using test::HueGap;
using test::WallHues;

TEST(PanoramaRenderer, FourColouredWallsAtTheirColumns) {
  WorldOptions wo;
  wo.stretch_max_length = 100.0;  // one stretch (one colour) per wall
  const Pose2 centre{2.5, 2.5, 0.0};
  // The first appearance seed whose four walls have clearly different hues.
  std::uint32_t seed = 1;
  std::array<double, 4> wall_hue{};
  for (; seed < 100; ++seed) {
    wall_hue = WallHues(test::BoxWorld(kSide, wo, seed), centre);
    bool distinct = true;
    for (int a = 0; a < 4; ++a) {
      for (int b = a + 1; b < 4; ++b) distinct = distinct && HueGap(wall_hue[a], wall_hue[b]) > 30;
    }
    if (distinct) break;
  }
  ASSERT_LT(seed, 100u);
  const FloorplanWorld world = test::BoxWorld(kSide, wo, seed);
  CameraOptions co;
  co.exposure_noise = 0.0;
  co.hue_noise_deg = 0.0;
  co.pixel_noise = 0.0;
  const auto hue_gap = HueGap;
  const PanoramaGeometry geometry;
  for (const double heading : {0.0, 0.5 * M_PI, 2.0}) {
    std::mt19937 rng(1);
    const Pose2 robot{centre.x, centre.y, heading};
    const RgbImage img = RenderPanorama(world, robot, co, {}, rng);
    ASSERT_EQ(img.width, 512);
    ASSERT_EQ(img.height, 256);
    for (int k = 0; k < 4; ++k) {
      // Robot-frame bearing of the wall's middle.
      const double bearing = k * 0.5 * M_PI - heading;
      const int col = static_cast<int>(geometry.BearingToColumn(bearing, img.width));
      const auto* p = img.at(col, img.height / 2);
      const double hue = RgbToHsv({p[0], p[1], p[2]})[0];
      EXPECT_LT(hue_gap(hue, wall_hue[k]), 3.0)
          << "heading " << heading << " wall " << k << " column " << col;
    }
    // The centre column looks at the robot's front.
    const auto* front = img.at(img.width / 2, img.height / 2);
    const int front_wall = heading == 0.0 ? 0 : 1;  // 2 rad from the centre also meets north
    EXPECT_LT(hue_gap(RgbToHsv({front[0], front[1], front[2]})[0], wall_hue[front_wall]), 3.0);
    // Ceiling above, floor below: the top and bottom rows are not a wall colour.
    const auto* top = img.at(0, 0);
    const auto* bottom = img.at(0, img.height - 1);
    EXPECT_GT(top[0] + top[1] + top[2], bottom[0] + bottom[1] + bottom[2]);
  }
}

TEST(PanoramaRenderer, WallGetsDarkerWithDistance) {
  WorldOptions wo;
  wo.stretch_max_length = 100.0;
  const FloorplanWorld world = test::BoxWorld(kSide, wo, 11);
  CameraOptions co;
  co.exposure_noise = 0.0;
  co.hue_noise_deg = 0.0;
  std::mt19937 rng(1);
  const PanoramaGeometry geometry;
  // Facing east: near the east wall vs. far from it.
  const RgbImage near = RenderPanorama(world, Pose2{4.0, 2.5, 0.0}, co, {}, rng);
  const RgbImage far = RenderPanorama(world, Pose2{1.0, 2.5, 0.0}, co, {}, rng);
  const int col = static_cast<int>(geometry.BearingToColumn(0.0, near.width));
  const auto value = [&](const RgbImage& im) {
    const auto* p = im.at(col, im.height / 2);
    return RgbToHsv({p[0], p[1], p[2]})[2];
  };
  EXPECT_GT(value(near), value(far));
}

TEST(OmniCamera, EquiangularProjectionRoundTrip) {
  OmniOptions o;
  for (double bearing : {0.0, 0.7, M_PI, 4.0}) {
    for (double elev_deg : {-40.0, 0.0, 25.0}) {
      double u = 0, v = 0, b = 0, e = 0;
      ASSERT_TRUE(o.Project(bearing, elev_deg * M_PI / 180.0, u, v));
      ASSERT_TRUE(o.Unproject(u, v, b, e));
      EXPECT_NEAR(b, bearing, 1e-9);
      EXPECT_NEAR(e * 180.0 / M_PI, elev_deg, 1e-9);
    }
  }
  // Equiangular: equal elevation steps are equal radius steps.
  double u0, v0, u1, v1, u2, v2;
  o.Project(0.0, -0.4, u0, v0);
  o.Project(0.0, -0.2, u1, v1);
  o.Project(0.0, 0.0, u2, v2);
  EXPECT_NEAR(v0 - v1, v1 - v2, 1e-9);
  EXPECT_GT(v0, v2);  // front is up: higher elevation, farther out, smaller v
  double b, e;
  EXPECT_FALSE(o.Unproject(0.5 * o.size - 0.5, 0.5 * o.size - 0.5, b, e));  // blind centre
  EXPECT_FALSE(o.Project(0.0, 80.0 * M_PI / 180.0, u0, v0));
}

TEST(OmniCamera, FourWallHuesAtTheirBearings) {
  WorldOptions wo;
  wo.stretch_max_length = 100.0;
  const Pose2 robot{2.5, 2.5, 0.4};
  std::uint32_t seed = 1;
  std::array<double, 4> wall_hue{};
  for (; seed < 100; ++seed) {
    wall_hue = WallHues(test::BoxWorld(kSide, wo, seed), robot);
    bool distinct = true;
    for (int a = 0; a < 4; ++a) {
      for (int b = a + 1; b < 4; ++b) distinct = distinct && HueGap(wall_hue[a], wall_hue[b]) > 30;
    }
    if (distinct) break;
  }
  ASSERT_LT(seed, 100u);
  const FloorplanWorld world = test::BoxWorld(kSide, wo, seed);
  CameraOptions co;
  co.exposure_noise = 0.0;
  co.hue_noise_deg = 0.0;
  std::mt19937 rng(1);
  const RgbImage omni = PanoramaToOmni(RenderPanorama(world, robot, co, {}, rng), OmniOptions{});
  for (int k = 0; k < 4; ++k) {
    double u = 0, v = 0;
    ASSERT_TRUE(OmniOptions{}.Project(k * 0.5 * M_PI - robot.phi, 0.0, u, v));
    const auto* p = omni.at(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)));
    EXPECT_LT(HueGap(RgbToHsv({p[0], p[1], p[2]})[0], wall_hue[k]), 3.0) << "wall " << k;
  }
}

}  // namespace
}  // namespace fp
