// fp-simulate end to end: rawlogs read back, truth, determinism, bad input, CARMEN replay
// (issue 3).
#include "fp/simulation/simulation.h"

#include <gtest/gtest.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/system/filesystem.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <string>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/truth_io.h"
#include "fp/test/rawlog_content.h"
#include "fp/test/small_office.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

using test::TempPath;

FloorplanRequest OfficeRequest(const std::string& mode, const std::string& out) {
  FloorplanRequest r = test::SmallOfficeRequest(mode, out);
  r.rooms = 3;
  r.places = 4;
  r.seed = 42;
  return r;
}

SimulatorConfig SmallConfig() {
  SimulatorConfig c;
  c.camera.width = 128;  // small images keep the tests fast
  c.camera.height = 64;
  c.laser.rays = 181;
  c.places.room_kind = RoomKind::kAny;  // the places tests expect the largest rooms
  return c;
}

std::set<std::string> Labels(const mrpt::obs::CSensoryFrame& sf) {
  std::set<std::string> labels;
  for (const auto& o : sf) labels.insert(o->sensorLabel);
  return labels;
}

TEST(SimulateFloorplan, PlacesRawlogReadsBackWithCountsLabelsAndTruth) {
  const std::string base = TempPath("places");
  const FloorplanRequest req = OfficeRequest("places", base);
  const SimulationSummary s = SimulateFloorplan(req, SmallConfig());
  EXPECT_EQ(s.frames, 12u);
  EXPECT_EQ(s.rooms_in_world, 7u);  // 3 + 3 rooms and the corridor
  const auto content = test::ReadRawlogContent(req.output);
  ASSERT_EQ(content.frames.size(), 12u);
  ASSERT_EQ(content.actions.size(), 12u);
  EXPECT_EQ(content.other, 0u);
  const std::set<std::string> expected = {"LASER_FRONT", "LASER_REAR", "CAMERA_PANO"};
  for (const auto& sf : content.frames) {
    EXPECT_EQ(sf->size(), 3u);
    EXPECT_EQ(Labels(*sf), expected);
    const auto img = sf->getObservationByClass<mrpt::obs::CObservationImage>();
    ASSERT_TRUE(img);
    EXPECT_EQ(img->image.getWidth(), 128u);
    EXPECT_EQ(img->image.getHeight(), 64u);
    EXPECT_TRUE(img->image.isColor());
    EXPECT_EQ(img->cameraParams.ncols, 128u);
    EXPECT_EQ(img->cameraParams.nrows, 64u);
    const auto scan = sf->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    ASSERT_TRUE(scan);
    EXPECT_EQ(scan->getScanSize(), 181u);
  }
  for (const auto& a : content.actions) EXPECT_EQ(a->size(), 0u);  // no odometry between places
  const auto truth = ReadTruthFile(req.truth);
  ASSERT_EQ(truth.size(), 12u);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(truth[i].room, static_cast<int>(i / 4));  // the 3 largest rooms, room-major
    EXPECT_EQ(truth[i].place, static_cast<int>(i % 4));
    EXPECT_DOUBLE_EQ(truth[i].pose.phi, 0.0);
  }
  EXPECT_LT(truth[0].timestamp, truth[1].timestamp);
  // Every place keeps min_wall_distance from the walls.
  const FloorplanWorld world(req.floorplan, req.rooms_image, "", WorldOptions{}, req.seed);
  for (const auto& t : truth) {
    int c = 0, r = 0;
    ASSERT_TRUE(world.CellOf(t.pose.x, t.pose.y, c, r));
    EXPECT_GE(world.clearance()[r * world.width() + c], PlaceOptions{}.min_wall_distance);
    EXPECT_EQ(world.RoomAt(t.pose.x, t.pose.y), t.room);
  }
}

TEST(SimulateFloorplan, PathHasOdometryAndRevisitsRooms) {
  const std::string base = TempPath("path");
  FloorplanRequest req = OfficeRequest("path", base);
  SimulatorConfig cfg = SmallConfig();
  cfg.path.step = 1.0;
  const SimulationSummary s = SimulateFloorplan(req, cfg);
  ASSERT_GE(s.room_order.size(), 3u);
  // Loops: some room is visited twice.
  const std::set<int> distinct(s.room_order.begin(), s.room_order.end());
  EXPECT_LT(distinct.size(), s.room_order.size());
  const auto content = test::ReadRawlogContent(req.output);
  ASSERT_EQ(content.frames.size(), s.frames);
  ASSERT_GT(s.frames, 20u);
  EXPECT_EQ(content.actions[0]->size(), 0u);
  const auto truth = ReadTruthFile(req.truth);
  ASSERT_EQ(truth.size(), s.frames);
  for (std::size_t i = 1; i < content.actions.size(); ++i) {
    ASSERT_EQ(content.actions[i]->size(), 1u);
    const auto move = content.actions[i]->getBestMovementEstimation();
    ASSERT_TRUE(move);
    // The odometry increment is near the true one (noise, but not arbitrary).
    const double true_step =
        std::hypot(truth[i].pose.x - truth[i - 1].pose.x, truth[i].pose.y - truth[i - 1].pose.y);
    const auto inc = move->poseChange->getMeanVal();
    EXPECT_NEAR(std::hypot(inc.x(), inc.y()), true_step, 0.3) << "frame " << i;
    EXPECT_LE(true_step, cfg.path.step + 0.05);
  }
  // Every truth pose is collision-free.
  const FloorplanWorld world(req.floorplan, req.rooms_image, "", cfg.world, req.seed);
  for (const auto& t : truth) {
    int c = 0, r = 0;
    ASSERT_TRUE(world.CellOf(t.pose.x, t.pose.y, c, r));
    EXPECT_GE(world.clearance()[r * world.width() + c], 0.5 * cfg.path.clearance);
  }
}

TEST(SimulateFloorplan, SameSeedSameBytesOtherSeedOtherBytes) {
  const std::string a = TempPath("a"), b = TempPath("b"), c = TempPath("c");
  SimulatorConfig cfg = SmallConfig();
  cfg.places.random_heading = true;
  FloorplanRequest ra = OfficeRequest("places", a);
  ra.people = 2;
  FloorplanRequest rb = ra;
  rb.output = b + ".rawlog";
  rb.truth = b + ".truth";
  FloorplanRequest rc = ra;
  rc.output = c + ".rawlog";
  rc.truth = c + ".truth";
  rc.seed = 43;
  SimulateFloorplan(ra, cfg);
  SimulateFloorplan(rb, cfg);
  SimulateFloorplan(rc, cfg);
  EXPECT_EQ(ReadWholeFile(ra.output), ReadWholeFile(rb.output));
  EXPECT_EQ(ReadWholeFile(ra.truth), ReadWholeFile(rb.truth));
  EXPECT_NE(ReadWholeFile(ra.output), ReadWholeFile(rc.output));
  EXPECT_NE(ReadWholeFile(ra.truth), ReadWholeFile(rc.truth));
}

TEST(SimulateFloorplan, BadInputGivesOneClearError) {
  const std::string base = TempPath("bad");
  const SimulatorConfig cfg = SmallConfig();
  const auto message = [&](FloorplanRequest r, SimulatorConfig c) -> std::string {
    try {
      SimulateFloorplan(r, c);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  FloorplanRequest missing = OfficeRequest("places", base);
  missing.floorplan = test::SmallOfficeDir() + "no_such_plan.png";
  EXPECT_NE(message(missing, cfg).find("no_such_plan.png: floor plan not found"),
            std::string::npos);

  SimulatorConfig bad_res = cfg;
  bad_res.world.resolution = 0.0;
  EXPECT_NE(message(OfficeRequest("places", base), bad_res).find("resolution"), std::string::npos);

  FloorplanRequest unknown_room = OfficeRequest("places", base);
  unknown_room.room_ids = "1,99";
  EXPECT_NE(message(unknown_room, cfg).find("room 99 does not exist"), std::string::npos);

  FloorplanRequest too_many = OfficeRequest("places", base);
  too_many.rooms = 50;
  EXPECT_NE(message(too_many, cfg).find("only 7 rooms"), std::string::npos);
  SimulatorConfig offices = cfg;
  offices.places.room_kind = RoomKind::kOffices;
  const std::string few = message(too_many, offices);
  EXPECT_NE(few.find("small_office.png (rooms "), std::string::npos) << few;
  EXPECT_NE(few.find("rooms qualify as offices"), std::string::npos) << few;

  const std::string black = base + "_black.png";
  cv::imwrite(black, cv::Mat(20, 30, CV_8U, cv::Scalar(0)));
  FloorplanRequest no_free = OfficeRequest("places", base);
  no_free.floorplan = black;
  no_free.rooms_image.clear();
  EXPECT_NE(message(no_free, cfg).find("no free space"), std::string::npos);

  const std::string text = base + "_text.png";
  WriteFileAtomically(text, "not an image\n");
  FloorplanRequest unreadable = OfficeRequest("places", base);
  unreadable.floorplan = text;
  EXPECT_NE(message(unreadable, cfg).find("_text.png: floor plan is not a readable image"),
            std::string::npos);

  FloorplanRequest other_size = OfficeRequest("places", base);
  other_size.rooms_image = black;
  EXPECT_NE(message(other_size, cfg).find("_black.png: image is 30x20"), std::string::npos);

  FloorplanRequest bad_mode = OfficeRequest("walk", base);
  EXPECT_NE(message(bad_mode, cfg).find("--mode"), std::string::npos);
  // Nothing was left behind under the output name.
  EXPECT_FALSE(mrpt::system::fileExists(base + ".rawlog"));
}

TEST(ReplayCarmen, KeepsTimeIncreasingAndPosesAsTruth) {
  const std::string dir = TempPath("carmen");
  // Two scans stamped alike (as in the orebro log), then an older one.
  WriteFileAtomically(dir + ".log",
                      "FLASER 3 1 2 3 0 0 0 0 0 0 5.0 h 5\n"
                      "FLASER 3 1 2 3 1 0 0 0 0 0 5.0 h 5\n"
                      "FLASER 3 1 2 3 2 0 1.5 0 0 0 4.0 h 4\n");
  const SimulationSummary s =
      ReplayCarmen(dir + ".log", dir + ".rawlog", dir + ".truth", 1, SimulatorConfig{});
  EXPECT_EQ(s.frames, 3u);
  EXPECT_EQ(s.timestamps_fixed, 2u);
  const auto truth = ReadTruthFile(dir + ".truth");
  ASSERT_EQ(truth.size(), 3u);
  EXPECT_NEAR(truth[0].timestamp, 5.0, 1e-6);
  EXPECT_NEAR(truth[1].timestamp, 5.1, 1e-6);
  EXPECT_NEAR(truth[2].timestamp, 5.2, 1e-6);
  EXPECT_DOUBLE_EQ(truth[2].pose.x, 2.0);
  EXPECT_DOUBLE_EQ(truth[2].pose.phi, 1.5);
  EXPECT_EQ(truth[2].room, -1);
  const auto content = test::ReadRawlogContent(dir + ".rawlog");
  ASSERT_EQ(content.actions.size(), 3u);
  EXPECT_EQ(content.actions[0]->size(), 0u);
  EXPECT_EQ(content.actions[2]->size(), 1u);
}

}  // namespace
}  // namespace fp
