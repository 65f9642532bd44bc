// Tests of the rawlog reader (issue 4): both MRPT formats written in code, frame grouping,
// odometry, and clear errors on missing or corrupt files.
#include "fp/sensors/rawlog_io.h"

#include <gtest/gtest.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/filesystem.h>

#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

mrpt::obs::CObservation2DRangeScan::Ptr TimedScan(const std::string& label, double t) {
  auto scan = mrpt::obs::CObservation2DRangeScan::Create();
  scan->sensorLabel = label;
  scan->timestamp = mrpt::Clock::fromDouble(t);
  scan->resizeScan(10);
  for (std::size_t i = 0; i < 10; ++i) {
    scan->setScanRange(i, 2.0f);
    scan->setScanRangeValidity(i, true);
  }
  return scan;
}

TEST(RawlogReader, ObservationsOnlyLogsAreGroupedByTimeAndSensor) {
  const std::string path = test::TempPath("obs.rawlog");
  {
    mrpt::io::CFileGZOutputStream out(path);
    auto arch = mrpt::serialization::archiveFrom(out);
    auto odo = mrpt::obs::CObservationOdometry::Create();
    odo->timestamp = mrpt::Clock::fromDouble(100.0);
    odo->odometry = mrpt::poses::CPose2D(1.0, 2.0, 0.5);
    arch << *odo;
    arch << *TimedScan("front", 100.01) << *TimedScan("rear", 100.02);  // frame 0
    arch << *TimedScan("front", 100.05);                                // same sensor: frame 1
    arch << *TimedScan("rear", 101.0);                                  // too late: frame 2
  }
  const auto frames = ReadRawlog(path);
  mrpt::system::deleteFile(path);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].scans.size(), 2u);
  ASSERT_TRUE(frames[0].odometry);
  EXPECT_DOUBLE_EQ(frames[0].odometry->x, 1.0);
  EXPECT_EQ(frames[1].scans.size(), 1u);
  EXPECT_EQ(frames[2].scans.size(), 1u);
  EXPECT_EQ(frames[2].index, 2u);
  ASSERT_TRUE(frames[2].odometry);  // the last odometry carries over
  EXPECT_DOUBLE_EQ(frames[2].odometry->phi, 0.5);
}

// MRPT's carmen2rawlog: each laser message as its odometry then its scan, every observation
// stamped alike (converted_log_faults.h). Each scan must get the pose written before it, not the
// next one's (which a frame open until the next scan of the same sensor took before).
TEST(RawlogReader, ConvertedCarmenLogsPairEachScanWithThePoseBeforeIt) {
  const std::string path = test::TempPath("carmen2rawlog.rawlog");
  const double stamp = 1798184714.741625;
  {
    mrpt::io::CFileGZOutputStream out(path);
    auto arch = mrpt::serialization::archiveFrom(out);
    for (int k = 0; k < 3; ++k) {
      auto odo = mrpt::obs::CObservationOdometry::Create();
      odo->sensorLabel = "ODOMETRY";
      odo->timestamp = mrpt::Clock::fromDouble(stamp);
      odo->odometry = mrpt::poses::CPose2D(1.0 * k, 0.0, 0.0);
      arch << *odo << *TimedScan("FLASER", stamp);
    }
  }
  RawlogReader reader(path);
  std::vector<SensorFrame> frames;
  for (SensorFrame f; reader.Next(f);) frames.push_back(f);
  mrpt::system::deleteFile(path);
  ASSERT_EQ(frames.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(frames[k].scans.size(), 1u) << k;
    ASSERT_TRUE(frames[k].odometry) << k;
    EXPECT_DOUBLE_EQ(frames[k].odometry->x, 1.0 * k) << k;
  }
  EXPECT_TRUE(reader.times_lost());
  ASSERT_FALSE(reader.warnings().empty());
  EXPECT_NE(reader.warnings().back().find("stamped alike"), std::string::npos);
}

// Odometry written between scans at its own times stays with the frame it falls in, and a log
// whose times tell its frames apart loses none.
TEST(RawlogReader, OdometryAfterAScanAtItsOwnTimeStartsTheNextFrame) {
  const std::string path = test::TempPath("odometry_between.rawlog");
  {
    mrpt::io::CFileGZOutputStream out(path);
    auto arch = mrpt::serialization::archiveFrom(out);
    for (int k = 0; k < 3; ++k) {
      auto odo = mrpt::obs::CObservationOdometry::Create();
      odo->timestamp = mrpt::Clock::fromDouble(10.0 + k);
      odo->odometry = mrpt::poses::CPose2D(1.0 * k, 0.0, 0.0);
      arch << *odo << *TimedScan("front", 10.01 + k);
    }
  }
  RawlogReader reader(path);
  std::vector<SensorFrame> frames;
  for (SensorFrame f; reader.Next(f);) frames.push_back(f);
  mrpt::system::deleteFile(path);
  ASSERT_EQ(frames.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_TRUE(frames[k].odometry) << k;
    EXPECT_DOUBLE_EQ(frames[k].odometry->x, 1.0 * k) << k;
  }
  EXPECT_FALSE(reader.times_lost());
  EXPECT_TRUE(reader.warnings().empty());
}

TEST(RawlogReader, SensorsAreSelectedByLabelAndAnAbsentLabelIsAnError) {
  const std::string path = test::TempPath("labels.rawlog");
  {
    mrpt::io::CFileGZOutputStream out(path);
    auto arch = mrpt::serialization::archiveFrom(out);
    arch << *TimedScan("front", 100.01) << *TimedScan("rear", 100.02);  // frame 0
    arch << *TimedScan("rear", 101.0);                                  // frame 1
  }
  RawlogOptions front;
  front.laser_labels = " front ";
  RawlogReader reader(path, front);
  std::vector<SensorFrame> frames;
  for (SensorFrame f; reader.Next(f);) frames.push_back(f);
  // The frames are those of the whole log (the truth files count them), without the rear scans.
  ASSERT_EQ(frames.size(), 2u);
  ASSERT_EQ(frames[0].scans.size(), 1u);
  EXPECT_EQ(frames[0].scans[0]->sensorLabel, "front");
  EXPECT_TRUE(frames[1].scans.empty());
  EXPECT_EQ(reader.laser_labels_seen(), (std::set<std::string>{"front", "rear"}));
  EXPECT_NO_THROW(reader.CheckSelectedLabelsSeen());

  RawlogOptions typo;
  typo.laser_labels = "front,LASER";
  RawlogReader wrong(path, typo);
  for (SensorFrame f; wrong.Next(f);) {
  }
  try {
    wrong.CheckSelectedLabelsSeen();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path +
                                         ": [rawlog] laser_labels names 'LASER', but the rawlog "
                                         "has no 2D laser scan labelled so (its labels: 'front', "
                                         "'rear')");
  }
  RawlogOptions empty_item;
  empty_item.camera_labels = "a,,b";
  try {
    RawlogReader bad(path, empty_item);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "[rawlog] camera_labels: empty label in 'a,,b'");
  }
  mrpt::system::deleteFile(path);
}

TEST(RawlogReader, SensoryFrameLogsAccumulateOdometry) {
  const std::string path = test::TempPath("sf.rawlog");
  {
    mrpt::io::CFileGZOutputStream out(path);
    auto arch = mrpt::serialization::archiveFrom(out);
    for (int k = 0; k < 3; ++k) {
      mrpt::obs::CActionCollection actions;
      mrpt::obs::CActionRobotMovement2D move;
      move.computeFromOdometry(mrpt::poses::CPose2D(1.0, 0.0, M_PI / 2),
                               mrpt::obs::CActionRobotMovement2D::TMotionModelOptions());
      actions.insert(move);
      mrpt::obs::CSensoryFrame sf;
      sf.insert(TimedScan("", 10.0 + k));
      arch << actions << sf;
    }
  }
  const auto frames = ReadRawlog(path);
  mrpt::system::deleteFile(path);
  ASSERT_EQ(frames.size(), 3u);
  ASSERT_TRUE(frames[2].odometry);
  // Three moves of 1 m forward then a quarter turn: (1,0) → (1,1) → (0,1).
  EXPECT_NEAR(frames[0].odometry->x, 1.0, 1e-6);
  EXPECT_NEAR(frames[1].odometry->y, 1.0, 1e-6);
  EXPECT_NEAR(frames[2].odometry->x, 0.0, 1e-6);
  EXPECT_NEAR(frames[2].odometry->y, 1.0, 1e-6);
  EXPECT_EQ(frames[1].scans.size(), 1u);
}

TEST(RawlogReader, MissingAndCorruptFilesNameTheFile) {
  try {
    RawlogReader r("/nonexistent/log.rawlog");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/log.rawlog"), std::string::npos);
  }
  const std::string path = test::TempPath("file.rawlog");
  {
    std::ofstream f(path, std::ios::binary);
    f << "this is not a rawlog at all, just some text to look like garbage bytes";
  }
  try {
    RawlogReader r(path);
    SensorFrame frame;
    while (r.Next(frame)) {
    }
    FAIL() << "no error on a corrupt rawlog";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  mrpt::system::deleteFile(path);
}

}  // namespace
}  // namespace fp
