// CARMEN replay on the first lines of a real log from ../shared/datasets (label "dataset").
#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/system/filesystem.h>
#include <zlib.h>

#include <sstream>

#include "fp/common/atomic_file.h"
#include "fp/common/truth_io.h"
#include "fp/simulation/carmen_log.h"
#include "fp/simulation/simulation.h"
#include "fp/test/rawlog_content.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

// The first `lines` lines of a gzip file.
std::string HeadOfGz(const std::string& path, int lines) {
  gzFile f = gzopen(path.c_str(), "rb");
  EXPECT_NE(f, nullptr) << path;
  std::string out;
  char buf[65536];
  for (int i = 0; i < lines && gzgets(f, buf, sizeof buf); ++i) out += buf;
  gzclose(f);
  return out;
}

TEST(CarmenReplay, FirstLinesOfARealLog) {
  const std::string log = std::string(FP_SHARED_DIR) + "/datasets/carmen/intel-corrected.log.gz";
  ASSERT_TRUE(mrpt::system::fileExists(log)) << log;
  const std::string head = HeadOfGz(log, 400);
  const std::string dir = test::TempPath("carmen");
  mrpt::system::createDirectory(dir);
  WriteFileAtomically(dir + "/head.log", head);
  const auto scans = ParseCarmenLog(head, "head");
  std::size_t flaser = 0;
  std::istringstream in(head);
  std::string line;
  while (std::getline(in, line)) flaser += line.rfind("FLASER ", 0) == 0 ? 1 : 0;
  ASSERT_GT(flaser, 3u);
  ASSERT_EQ(scans.size(), flaser);

  SimulatorConfig cfg;
  const auto s = ReplayCarmen(dir + "/head.log", dir + "/head.rawlog", dir + "/head.truth", 7, cfg);
  EXPECT_EQ(s.frames, flaser);
  const auto content = test::ReadRawlogContent(dir + "/head.rawlog");
  ASSERT_EQ(content.frames.size(), flaser);
  const auto truth = ReadTruthFile(dir + "/head.truth");
  ASSERT_EQ(truth.size(), flaser);
  for (std::size_t i = 0; i < flaser; ++i) {
    ASSERT_EQ(content.frames[i]->size(), 1u);
    const auto scan =
        content.frames[i]->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    ASSERT_TRUE(scan);
    EXPECT_EQ(scan->sensorLabel, "LASER_FRONT");
    ASSERT_EQ(scan->getScanSize(), scans[i].ranges.size());
    for (std::size_t k = 0; k < scan->getScanSize(); ++k) {
      if (scans[i].ranges[k] < cfg.carmen.max_range) {
        EXPECT_FLOAT_EQ(scan->getScanRange(k), scans[i].ranges[k]);
      } else {
        EXPECT_FALSE(scan->getScanRangeValidity(k));
      }
    }
    EXPECT_DOUBLE_EQ(truth[i].pose.x, std::round(scans[i].pose.x * 1e4) / 1e4);
    EXPECT_EQ(truth[i].room, -1);
    EXPECT_EQ(content.actions[i]->size(), i == 0 ? 0u : 1u);
  }
  // Same seed, same bytes.
  ReplayCarmen(dir + "/head.log", dir + "/again.rawlog", "", 7, cfg);
  EXPECT_EQ(ReadWholeFile(dir + "/head.rawlog"), ReadWholeFile(dir + "/again.rawlog"));
}

}  // namespace
}  // namespace fp
