// fp-simulate end to end: rawlogs read back, truth, determinism, bad input, CARMEN (issue 3).
#include "fp/simulation/simulation.h"

#include <gtest/gtest.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/system/filesystem.h>
#include <zlib.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/truth_io.h"
#include "fp/sensors/panorama_geometry.h"
#include "fp/simulation/carmen_log.h"
#include "fp/simulation/colour.h"
#include "fp/simulation/panorama_renderer.h"
#include "fp/test/box_worlds.h"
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
    EXPECT_DOUBLE_EQ(truth[i].phi, 0.0);
  }
  EXPECT_LT(truth[0].timestamp, truth[1].timestamp);
  // Every place keeps min_wall_distance from the walls.
  const FloorplanWorld world(req.floorplan, req.rooms_image, "", WorldOptions{}, req.seed);
  for (const auto& t : truth) {
    int c = 0, r = 0;
    ASSERT_TRUE(world.CellOf(t.x, t.y, c, r));
    EXPECT_GE(world.clearance()[r * world.width() + c], PlaceOptions{}.min_wall_distance);
    EXPECT_EQ(world.RoomAt(t.x, t.y), t.room);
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
    const double true_step = std::hypot(truth[i].x - truth[i - 1].x, truth[i].y - truth[i - 1].y);
    const auto inc = move->poseChange->getMeanVal();
    EXPECT_NEAR(std::hypot(inc.x(), inc.y()), true_step, 0.3) << "frame " << i;
    EXPECT_LE(true_step, cfg.path.step + 0.05);
  }
  // Every truth pose is collision-free.
  const FloorplanWorld world(req.floorplan, req.rooms_image, "", cfg.world, req.seed);
  for (const auto& t : truth) {
    int c = 0, r = 0;
    ASSERT_TRUE(world.CellOf(t.x, t.y, c, r));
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
  EXPECT_DOUBLE_EQ(truth[2].x, 2.0);
  EXPECT_DOUBLE_EQ(truth[2].phi, 1.5);
  EXPECT_EQ(truth[2].room, -1);
  const auto content = test::ReadRawlogContent(dir + ".rawlog");
  ASSERT_EQ(content.actions.size(), 3u);
  EXPECT_EQ(content.actions[0]->size(), 0u);
  EXPECT_EQ(content.actions[2]->size(), 1u);
}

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
  const RgbImage pano = RenderPanorama(world, Pose2{2.5, 2.5, 0.0}, co, {}, rng);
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

TEST(SimulatorConfig, SampleIniListsEveryKeyWithItsDefault) {
  const std::string ini = std::string(FP_SOURCE_DIR) + "/apps/fp-simulate/fp-simulate.ini";
  const SimulatorConfig loaded = LoadSimulatorConfig(ini);
  EXPECT_EQ(FormatSimulatorConfig(loaded), FormatSimulatorConfig(SimulatorConfig{}));
  // Every key the code knows appears in the sample, in its section.
  const std::string sample = ReadWholeFile(ini);
  std::istringstream keys(FormatSimulatorConfig(SimulatorConfig{}));
  std::string line;
  while (std::getline(keys, line)) {
    const auto eq = line.find('=');
    if (line.empty() || line[0] == '[' || eq == std::string::npos) continue;
    std::string key = line.substr(0, eq);
    key.erase(key.find_last_not_of(" \t") + 1);
    EXPECT_NE(sample.find("\n" + key + " = "), std::string::npos) << key;
  }
}

TEST(SimulatorConfig, InvalidValueNamesFileAndKey) {
  const std::string path = TempPath("bad.ini");
  WriteFileAtomically(path, "[simulated_camera]\nwidth = 3\n");
  try {
    LoadSimulatorConfig(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": [simulated_camera] width="), std::string::npos)
        << e.what();
  }
}

TEST(SimulatorConfig, UnknownSectionOrKeyNamesFileAndIt) {
  // A typo must not leave a setting silently at its default.
  const std::string path = TempPath("typo.ini");
  WriteFileAtomically(path, "[simulated_camera]\nwidht = 512\n");
  try {
    LoadSimulatorConfig(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": [simulated_camera] has no key 'widht' (a typo?)");
  }
  WriteFileAtomically(path, "[camera]\nwidth = 512\n");  // fp-extract's section, not ours
  try {
    LoadSimulatorConfig(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": unknown section [camera]");
  }
}

TEST(CarmenLog, ParsesFlaserAndNamesTheBadLine) {
  const std::string log =
      "# comment\n"
      "PARAM robot_frontlaser_offset 0.1 nohost 0\n"
      "FLASER 3 1.0 2.0 50 0.5 0.25 0.1 0 0 0 12.5 host 12.5\n"
      "ODOM 0 0 0 0 0 0 13 host 13\n"
      "FLASER 3 1.5 2.5 3.5 0.6 0.25 0.2 0 0 0 13.5 host 13.5\n";
  const auto scans = ParseCarmenLog(log, "test.log");
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans[0].ranges, (std::vector<float>{1.0f, 2.0f, 50.0f}));
  EXPECT_DOUBLE_EQ(scans[0].pose.x, 0.5);
  EXPECT_DOUBLE_EQ(scans[0].pose.phi, 0.1);
  EXPECT_DOUBLE_EQ(scans[0].timestamp, 12.5);
  EXPECT_DOUBLE_EQ(scans[0].laser.x, 0.1);
  EXPECT_EQ(scans[1].line, 5u);
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      ParseCarmenLog(text, "bad.log");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("ODOM 0 0 0\nFLASER 3 1.0 x 3.0 0 0 0 0 0 0 1\n").find("bad.log:2:"),
            std::string::npos);
  EXPECT_NE(error_of("FLASER 3 1.0 2.0\n").find("bad.log:1: FLASER: too few fields"),
            std::string::npos);
  EXPECT_NE(error_of("FLASER -3 1 2\n").find("bad.log:1:"), std::string::npos);
  EXPECT_NE(error_of("ODOM 0 0 0\n").find("no FLASER"), std::string::npos);
  EXPECT_THROW(ReadCarmenLog("/no/such/log.gz"), Error);
  // A truncated gzip file is reported, not silently cut short.
  const std::string gz = TempPath("cut.log.gz");
  {
    gzFile f = gzopen(gz.c_str(), "wb");
    std::string body;
    for (int i = 0; i < 2000; ++i)
      body += "FLASER 3 1 2 3 0 0 0 0 0 0 " + std::to_string(i) + " h 0\n";
    gzwrite(f, body.data(), static_cast<unsigned>(body.size()));
    gzclose(f);
  }
  const std::string whole = ReadWholeFile(gz);
  WriteFileAtomically(gz, whole.substr(0, whole.size() / 2));
  try {
    ReadCarmenLog(gz);
    ADD_FAILURE() << "no error for a truncated log";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fp
