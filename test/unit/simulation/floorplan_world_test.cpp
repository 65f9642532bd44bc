// Floor-plan worlds: wall colours from a file, a changed plan, people around the robot.
#include "fp/simulation/floorplan_world.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "fp/common/error.h"
#include "fp/sensors/panorama_geometry.h"
#include "fp/simulation/colour.h"
#include "fp/simulation/panorama_renderer.h"
#include "fp/test/box_worlds.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

using test::TempPath;

TEST(FloorplanWorld, WallColoursFromAFile) {
  // A 5 m box plan; the colours image paints the east wall pure red.
  const std::string base = TempPath("painted");
  cv::Mat plan(100, 100, CV_8U, cv::Scalar(255));
  cv::rectangle(plan, {0, 0}, {99, 99}, cv::Scalar(0), 1);
  cv::Mat colours(100, 100, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::line(colours, {99, 0}, {99, 99}, cv::Scalar(0, 0, 255), 1);  // BGR red
  cv::imwrite(base + "_plan.png", plan);
  cv::imwrite(base + "_colours.png", colours);
  const FloorplanWorld world(base + "_plan.png", "", "", WorldOptions{}, 3, base + "_colours.png");
  const RayHit east = world.CastRay(2.5, 2.5, 0.0, 30.0);
  const RayHit north = world.CastRay(2.5, 2.5, 0.5 * M_PI, 30.0);
  EXPECT_EQ(world.CellColour(east.cell), (std::array<std::uint8_t, 3>{255, 0, 0}));
  EXPECT_NE(world.CellColour(north.cell), (std::array<std::uint8_t, 3>{255, 0, 0}));
  CameraOptions co;
  co.exposure_noise = 0.0;
  co.hue_noise_deg = 0.0;
  std::mt19937 rng(1);
  const RgbImage pano = RenderPanorama(world, Pose2D{2.5, 2.5, 0.0}, co, {}, rng);
  const auto* p = pano.at(static_cast<int>(PanoramaGeometry{}.BearingToColumn(0.0, pano.width)),
                          pano.height / 2);
  const auto hsv = RgbToHsv({p[0], p[1], p[2]});
  EXPECT_TRUE(hsv[0] < 2.0 || hsv[0] > 358.0) << hsv[0];
  EXPECT_GT(hsv[1], 0.95);
  EXPECT_THROW(FloorplanWorld(base + "_plan.png", "", "", WorldOptions{}, 3, base + "_none.png"),
               Error);
}

TEST(FloorplanWorld, ChangedPlanAddsObstaclesKeepsRoomsAndColours) {
  const std::string base = TempPath("changed");
  cv::Mat plan(100, 100, CV_8U, cv::Scalar(255));
  cv::rectangle(plan, {0, 0}, {99, 99}, cv::Scalar(0), 1);
  cv::Mat changed = plan.clone();
  cv::rectangle(changed, {70, 45}, {75, 55}, cv::Scalar(0), cv::FILLED);  // a cupboard east
  cv::imwrite(base + "_plan.png", plan);
  cv::imwrite(base + "_changed.png", changed);
  const FloorplanWorld empty(base + "_plan.png", "", "", WorldOptions{}, 9);
  const FloorplanWorld furnished(base + "_plan.png", "", base + "_changed.png", WorldOptions{}, 9);
  // The laser sees the cupboard (x from 3.5 m) instead of the wall (4.95 m).
  EXPECT_NEAR(empty.CastRay(2.5, 2.5, 0.0, 30.0).range, 2.45, 1e-9);
  const RayHit hit = furnished.CastRay(2.5, 2.5, 0.0, 30.0);
  EXPECT_NEAR(hit.range, 1.0, 1e-9);
  EXPECT_TRUE(furnished.IsFurniture(hit.cell));
  // Same rooms, same wall colours.
  EXPECT_EQ(empty.rooms().size(), furnished.rooms().size());
  EXPECT_EQ(empty.RoomAt(4.0, 2.5), furnished.RoomAt(4.0, 2.5));
  const RayHit north = empty.CastRay(2.5, 2.5, 0.5 * M_PI, 30.0);
  EXPECT_EQ(empty.CellColour(north.cell), furnished.CellColour(north.cell));
  // The camera looks over the furniture: the wall behind it is still there.
  EXPECT_NEAR(furnished.CastRay(2.5, 2.5, 0.0, 30.0, {}, false).range, 2.45, 1e-9);
}

TEST(FloorplanWorld, PeopleAroundTheRobotOcclude) {
  WorldOptions wo;
  const FloorplanWorld world = test::BoxWorld(200, wo);  // 10 m box
  const auto people = world.PeopleFor(3, 5, 0, 5.0, 5.0);
  ASSERT_EQ(people.size(), 3u);
  for (const Person& p : people) {
    const double d = std::hypot(p.x - 5.0, p.y - 5.0);
    EXPECT_GE(d, 1.0);
    EXPECT_LE(d, 4.0);
    const RayHit hit = world.CastRay(5.0, 5.0, std::atan2(p.y - 5.0, p.x - 5.0), 30.0, people);
    EXPECT_GE(hit.person, 0);
    EXPECT_NEAR(hit.range, d - wo.person_radius, 0.3);
  }
  // Other frames, other places; same frame, same places.
  EXPECT_NE(world.PeopleFor(3, 5, 1, 5.0, 5.0)[0].x, people[0].x);
  EXPECT_EQ(world.PeopleFor(3, 5, 0, 5.0, 5.0)[0].x, people[0].x);
}

}  // namespace
}  // namespace fp
