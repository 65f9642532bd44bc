// The realistic appearance ([world] appearance = realistic) and the camera's realism options:
// paint of low saturation, posters and windows on the walls, door frames at doorways, drawn to
// their heights; ceiling-lit walls; blur that wraps around the panorama (issue 15, item 2).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fp/sensors/panorama_geometry.h"
#include "fp/simulation/colour.h"
#include "fp/simulation/floorplan_world.h"
#include "fp/simulation/panorama_renderer.h"
#include "fp/test/box_worlds.h"

namespace fp {
namespace {

WorldOptions Realistic() {
  WorldOptions o;
  o.appearance = WallAppearance::kRealistic;
  return o;
}

std::array<double, 3> Hsv(const std::uint8_t* p) {
  return RgbToHsv({p[0], p[1], p[2]});
}

TEST(RealisticAppearance, WallsArePaintOfLowSaturationAndSomeCarryPostersOrWindows) {
  int posters = 0, windows = 0;
  for (std::uint32_t seed = 1; seed <= 30; ++seed) {
    const FloorplanWorld world = test::BoxWorld(test::kBoxSide, Realistic(), seed);
    for (int i = 0; i < world.width() * world.height(); ++i) {
      if (!world.IsOccupied(i % world.width(), i / world.width())) continue;
      // The measured paint stays below saturation 0.47 (quantile 0.88; 8-bit rounding aside);
      // the flat world has 0.35-0.9.
      EXPECT_LE(RgbToHsv(world.CellColour(i))[1], 0.48) << "seed " << seed;
      if (const Decoration* d = world.DecorationAt(i)) {
        const auto hsv = RgbToHsv(d->rgb);
        EXPECT_LT(d->bottom, d->top);
        posters += hsv[1] > 0.5 && d->bottom >= 0.9 && d->top <= 2.3;
        windows += hsv[2] >= 0.89 && d->bottom == 0.9 && d->top == 2.1;
      }
    }
  }
  EXPECT_GT(posters, 0);
  EXPECT_GT(windows, 0);  // the box's walls are exterior: nothing is free behind them
}

TEST(RealisticAppearance, DoorwaysGetFramesAndTheFlatWorldHasNoDecoration) {
  // A 5 m box whose east wall has a 1 m doorway (free cells of no room: a closing line).
  const int side = test::kBoxSide;
  std::vector<std::uint8_t> occ(side * side, 0);
  std::vector<int> rooms(occ.size(), 0);
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      if (r == 0 || c == 0 || r == side - 1 || c == side - 1) {
        occ[r * side + c] = 1;
        rooms[r * side + c] = -1;
      }
    }
  }
  for (int r = 40; r < 60; ++r) occ[r * side + side - 1] = 0;  // the doorway, label −1
  const FloorplanWorld world(side, side, occ, rooms, Realistic(), 1);
  for (int r : {38, 39, 60, 61}) {  // the jambs beside it
    const Decoration* frame = world.DecorationAt(r * side + side - 1);
    ASSERT_NE(frame, nullptr) << r;
    EXPECT_EQ(frame->bottom, 0.0);
    EXPECT_EQ(frame->top, world.options().door_height);
  }
  const FloorplanWorld flat(side, side, occ, rooms, WorldOptions{}, 1);
  for (int i = 0; i < side * side; ++i) EXPECT_EQ(flat.DecorationAt(i), nullptr);
}

TEST(RealisticAppearance, DecorationsAreDrawnOverTheirHeightsOnly) {
  const Pose2D centre{2.5, 2.5, 0.0};
  CameraOptions co = test::CameraWithoutColourNoise();
  const PanoramaGeometry geometry;
  int checked = 0;
  for (std::uint32_t seed = 1; seed <= 30 && checked == 0; ++seed) {
    const FloorplanWorld world = test::BoxWorld(test::kBoxSide, Realistic(), seed);
    std::mt19937 rng(1);
    const RgbImage pano = RenderPanorama(world, centre, co, {}, rng);
    for (int col = 0; col < pano.width; ++col) {
      const double angle = centre.phi + geometry.ColumnToBearing(col, pano.width);  // as drawn
      const RayHit hit = world.CastRay(centre.x, centre.y, angle, co.max_range);
      const Decoration* d = hit.hit ? world.DecorationAt(hit.cell) : nullptr;
      if (d == nullptr || RgbToHsv(d->rgb)[1] < 0.5) continue;  // a poster
      const auto row_at = [&](double h) {
        const double elev = std::atan2(h - co.camera_height, hit.range);
        return static_cast<int>((0.5 - elev / M_PI) * pano.height);
      };
      EXPECT_GT(Hsv(pano.at(col, row_at(0.5 * (d->bottom + d->top))))[1], 0.4) << col;
      EXPECT_LE(Hsv(pano.at(col, row_at(0.3)))[1], 0.48) << col;  // the paint below it
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(RealisticCamera, CeilingLightDarkensWallsTowardsTheFloor) {
  const FloorplanWorld world = test::BoxWorld(test::kBoxSide, WorldOptions{}, 1);
  CameraOptions co = test::CameraWithoutColourNoise();
  co.vertical_shading = 0.5;
  std::mt19937 rng(1);
  const RgbImage pano = RenderPanorama(world, Pose2D{2.5, 2.5, 0.0}, co, {}, rng);
  const int col = pano.width / 2;  // the east wall, 2.45 m away
  const auto row_at = [&](double h) {
    return static_cast<int>((0.5 - std::atan2(h - co.camera_height, 2.45) / M_PI) * pano.height);
  };
  EXPECT_LT(Hsv(pano.at(col, row_at(0.2)))[2], 0.8 * Hsv(pano.at(col, row_at(2.2)))[2]);
}

TEST(RealisticCamera, BlurSoftensEdgesAndWrapsAroundTheTurn) {
  const FloorplanWorld world = test::BoxWorld(test::kBoxSide, WorldOptions{}, 1);
  CameraOptions co = test::CameraWithoutColourNoise();
  const auto largest_step = [&](const RgbImage& img, int row) {
    int step = 0;
    for (int c = 0; c < img.width; ++c) {
      const int next = (c + 1) % img.width;  // the last column is next to the first
      for (int k = 0; k < 3; ++k) {
        step = std::max(step, std::abs(img.at(next, row)[k] - img.at(c, row)[k]));
      }
    }
    return step;
  };
  std::mt19937 a(1), b(1);
  // Heading such that a wall corner (a colour step) falls on the seam between the last and
  // the first column.
  const Pose2D robot{2.5, 2.5, M_PI + M_PI / 4};
  const RgbImage sharp = RenderPanorama(world, robot, co, {}, a);
  co.blur_sigma = 2.0;
  const RgbImage soft = RenderPanorama(world, robot, co, {}, b);
  ASSERT_EQ(soft.width, sharp.width);
  ASSERT_EQ(soft.height, sharp.height);
  const int row = sharp.height / 2;
  EXPECT_LT(largest_step(soft, row), largest_step(sharp, row) / 2);
}

}  // namespace
}  // namespace fp
