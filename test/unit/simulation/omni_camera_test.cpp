// The simulated omnidirectional camera: its projection, and a box world's walls at their bearings.
#include "fp/simulation/omni_camera.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "fp/simulation/colour.h"
#include "fp/simulation/panorama_renderer.h"
#include "fp/test/box_worlds.h"

namespace fp {
namespace {

constexpr int kSide = test::kBoxSide;  // 5 m: inner faces at 0.05 m and 4.95 m

using test::HueGap;
using test::WallHues;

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
  const Pose2D robot{2.5, 2.5, 0.4};
  const test::DistinctWalls walls = test::BoxWithDistinctWalls(kSide, robot);
  ASSERT_TRUE(walls.found);
  const CameraOptions co = test::CameraWithoutColourNoise();
  std::mt19937 rng(1);
  const RgbImage omni =
      PanoramaToOmni(RenderPanorama(walls.world, robot, co, {}, rng), OmniOptions{});
  for (int k = 0; k < 4; ++k) {
    double u = 0, v = 0;
    ASSERT_TRUE(OmniOptions{}.Project(k * 0.5 * M_PI - robot.phi, 0.0, u, v));
    const auto* p = omni.at(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v)));
    EXPECT_LT(HueGap(RgbToHsv({p[0], p[1], p[2]})[0], walls.hues[k]), 3.0) << "wall " << k;
  }
}

}  // namespace
}  // namespace fp
