// The simulated panorama against synthetic box worlds (issue 3, Tests).
#include "fp/simulation/panorama_renderer.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "fp/sensors/panorama_geometry.h"
#include "fp/simulation/colour.h"
#include "fp/test/box_worlds.h"

namespace fp {
namespace {

constexpr int kSide = test::kBoxSide;  // 5 m: inner faces at 0.05 m and 4.95 m

using test::HueGap;
using test::WallHues;

TEST(PanoramaRenderer, FourColouredWallsAtTheirColumns) {
  const Pose2D centre{2.5, 2.5, 0.0};
  const test::DistinctWalls walls = test::BoxWithDistinctWalls(kSide, centre);
  ASSERT_TRUE(walls.found);
  CameraOptions co = test::CameraWithoutColourNoise();
  co.pixel_noise = 0.0;
  const auto hue_gap = HueGap;
  const PanoramaGeometry geometry;
  for (const double heading : {0.0, 0.5 * M_PI, 2.0}) {
    std::mt19937 rng(1);
    const Pose2D robot{centre.x, centre.y, heading};
    const RgbImage img = RenderPanorama(walls.world, robot, co, {}, rng);
    ASSERT_EQ(img.width, 512);
    ASSERT_EQ(img.height, 256);
    for (int k = 0; k < 4; ++k) {
      // Robot-frame bearing of the wall's middle.
      const double bearing = k * 0.5 * M_PI - heading;
      const int col = static_cast<int>(geometry.BearingToColumn(bearing, img.width));
      const auto* p = img.at(col, img.height / 2);
      const double hue = RgbToHsv({p[0], p[1], p[2]})[0];
      EXPECT_LT(hue_gap(hue, walls.hues[k]), 3.0)
          << "heading " << heading << " wall " << k << " column " << col;
    }
    // The centre column looks at the robot's front.
    const auto* front = img.at(img.width / 2, img.height / 2);
    const int front_wall = heading == 0.0 ? 0 : 1;  // 2 rad from the centre also meets north
    EXPECT_LT(hue_gap(RgbToHsv({front[0], front[1], front[2]})[0], walls.hues[front_wall]), 3.0);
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
  const RgbImage near = RenderPanorama(world, Pose2D{4.0, 2.5, 0.0}, co, {}, rng);
  const RgbImage far = RenderPanorama(world, Pose2D{1.0, 2.5, 0.0}, co, {}, rng);
  const int col = static_cast<int>(geometry.BearingToColumn(0.0, near.width));
  const auto value = [&](const RgbImage& im) {
    const auto* p = im.at(col, im.height / 2);
    return RgbToHsv({p[0], p[1], p[2]})[2];
  };
  EXPECT_GT(value(near), value(far));
}

}  // namespace
}  // namespace fp
