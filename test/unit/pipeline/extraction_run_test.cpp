// Tests of a whole extraction run (what fp-extract does): a rawlog written in code with a truth
// file, every frame vs place events (by distance, and topo-slam's), labels and poses.
#include "fp/pipeline/extraction_run.h"

#include <gtest/gtest.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/filesystem.h>

#include <cmath>

#include "fp/common/error.h"
#include "fp/common/truth_io.h"
#include "fp/pipeline/topo_slam_run.h"
#include "fp/test/synthetic_scans.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

// Ten frames 0.4 m apart: odometry, then a 360° scan of a 6 m × 4 m room.
// Ten frames 0.4 m apart, each with odometry and (unless `with_scans` is false) a laser scan.
std::string WriteLog(bool with_scans = true) {
  const std::string path = test::TempPath("run.rawlog");
  mrpt::io::CFileGZOutputStream out(path);
  auto arch = mrpt::serialization::archiveFrom(out);
  for (int k = 0; k < 10; ++k) {
    const double t = 100.0 + k, rx = 1.0 + 0.4 * k, ry = 2.0;
    auto odo = mrpt::obs::CObservationOdometry::Create();
    odo->timestamp = mrpt::Clock::fromDouble(t);
    odo->odometry = mrpt::poses::CPose2D(rx, ry, 0);
    arch << *odo;
    if (!with_scans) continue;
    auto scan = test::FullTurnRoomScan(6.0, 4.0, rx, ry);
    scan->timestamp = mrpt::Clock::fromDouble(t + 0.01);
    arch << *scan;
  }
  return path;
}

TEST(ExtractionRun, RawlogWithTruthGivesLabelsPosesAndPlaceEvents) {
  const std::string log = WriteLog();
  const std::string truth = test::TempPath("file.truth");
  std::vector<TruthRecord> records;
  for (int k = 0; k < 10; ++k) {
    records.push_back({100.0 + k, {10.0 + k, 0.0, 0.0}, k < 5 ? 3 : -1, k});
  }
  WriteTruthFile(truth, records);

  Config cfg;
  ExtractionStats stats;
  const auto every = ExtractFromRawlog(log, truth, cfg, stats);
  ASSERT_EQ(every.size(), 10u);
  EXPECT_EQ(stats.inputs, 10u);
  EXPECT_EQ(stats.format, "observations-only");
  EXPECT_EQ(every[2].id, "2");
  EXPECT_EQ(every[2].label, "room_3");
  EXPECT_EQ(every[7].label, "");
  ASSERT_TRUE(every[7].pose);
  EXPECT_DOUBLE_EQ(every[7].pose->x, 17.0);
  int corners = 0;
  for (const auto& f : every[0].features) corners += f.symbol == 'c' ? 1 : 0;
  EXPECT_EQ(corners, 4);

  // One place every 1 m of odometry: frames 0, 3, 6, 9 (0.4 m apart: 1.2 m ≥ 1 m).
  cfg.extract.place_mode = PlaceMode::kDistance;
  cfg.extract.place_distance_m = 1.0;
  ExtractionStats stats2;
  const auto places = ExtractFromRawlog(log, "", cfg, stats2);
  ASSERT_EQ(places.size(), 4u);
  EXPECT_EQ(places[1].id, "3");
  ASSERT_TRUE(places[1].pose);  // odometry pose without truth
  EXPECT_NEAR(places[1].pose->x, 2.2, 1e-9);

  // A truth file shorter than the log is an error naming it.
  records.resize(4);
  WriteTruthFile(truth, records);
  ExtractionStats stats3;
  try {
    ExtractFromRawlog(log, truth, Config(), stats3);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(truth), std::string::npos);
  }
  mrpt::system::deleteFile(log);
  mrpt::system::deleteFile(truth);
}

TEST(ExtractionRun, EventsModeTakesTheFramesTopoSlamTakes) {
  // One rule for every tool: fp-extract's "events" places are topo-slam's place events.
  const std::string log = WriteLog();
  Config cfg;
  cfg.extract.place_mode = PlaceMode::kEvents;
  cfg.events.travel_distance = 1.0;  // frames 0.4 m apart
  // fp-extract records the wheel odometry; topo-slam, unless told not to, the scan-matched one.
  cfg.scan_odometry.enabled = false;
  ExtractionStats stats;
  const auto places = ExtractFromRawlog(log, "", cfg, stats);
  TopoSlamInputs in;
  in.rawlog = log;
  const TopoSlamRunResult slam = RunTopoSlam(cfg, in);
  ASSERT_EQ(places.size(), slam.trace.size());
  EXPECT_GE(places.size(), 3u);  // the first frame, then every >= 1 m (or a type change)
  EXPECT_LT(places.size(), 10u);
  for (std::size_t i = 0; i < places.size(); ++i) {
    ASSERT_TRUE(places[i].pose);
    EXPECT_DOUBLE_EQ(places[i].pose->x, slam.trace[i].odometry.x) << i;
  }
  mrpt::system::deleteFile(log);
}

TEST(TopoSlamRun, ARawlogWithoutLaserOrCameraIsAnErrorNamingIt) {
  // Odometry alone describes no place: an empty map with exit 0 would look like a run.
  const std::string log = WriteLog(/*with_scans=*/false);
  TopoSlamInputs in;
  in.rawlog = log;
  try {
    RunTopoSlam(Config(), in);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(log), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("laser scan"), std::string::npos) << e.what();
  }
  // With scans, the summary counts the frames and their sensors.
  const std::string good = WriteLog();
  in.rawlog = good;
  const TopoSlamRunResult r = RunTopoSlam(Config(), in);
  EXPECT_EQ(r.summary.frames_with_scans, r.summary.frames);
  EXPECT_GE(r.summary.frames, 10);
  EXPECT_EQ(r.summary.frames_with_images, 0);
  mrpt::system::deleteFile(log);
  mrpt::system::deleteFile(good);
}

}  // namespace
}  // namespace fp
