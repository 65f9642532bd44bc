// The shared CARMEN logs through MRPT's own converter, as a user with a Radish log runs them:
// gunzip, `carmen2rawlog -i LOG -o X.rawlog`, `topo-slam -i X.rawlog`. The rawlog's faults
// (converted_log_faults.h: a 90° aperture, no max range, every frame stamped alike; rawlog_io.h:
// the odometry written before each scan) are undone and said, and the map closes its loops as
// the replay's does (fp-simulate --carmen, loop_closure_dataset_test.cpp). The truth is the
// replay's of the same log (seed 1), matched line by line, as the rawlog's times are lost.
// Measured (README "Your own data"): intel 136/146 recognised, 0 of 137 merges false; aces
// 26/31, 0/26; freiburg-101 28/30, 0/35; orebro 17/19, 0/18. The replay, seed 1: 136/145,
// 27/29, 31/31, 17/20.
#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>
#include <zlib.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/topo_slam_run.h"
#include "fp/simulation/simulation.h"
#include "fp/test/source_dir.h"
#include "shared_plan_tour.h"

namespace fp {
namespace {

const char* const kConverter = "/usr/bin/carmen2rawlog";  // Debian's mrpt-apps

// The text of a gzip file.
std::string Gunzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  EXPECT_NE(f, nullptr) << path;
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while (f && (n = gzread(f, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  if (f) gzclose(f);
  return text;
}

struct Floors {
  const char* log;
  double recall;        ///< recognised / true revisits at least
  bool aperture_wrong;  ///< 180 or 181 rays, which carmen2rawlog spreads over 90°
};

class ConvertedCarmenLoops : public ::testing::TestWithParam<Floors> {};

TEST_P(ConvertedCarmenLoops, CloseAsTheReplayDoesAndSayWhatTheConverterLost) {
  const Floors floors = GetParam();
  const std::string name = floors.log;
  ASSERT_TRUE(mrpt::system::fileExists(kConverter))
      << kConverter << " (Debian package mrpt-apps; scripts/setup-deps installs it)";
  const std::string dir = ScratchDir("converted_" + name);
  const std::string gz = kShared + "/carmen/" + name + "-corrected.log.gz";
  ASSERT_TRUE(mrpt::system::fileExists(gz)) << gz;
  WriteFileAtomically(dir + "/x.log", Gunzip(gz));
  const std::string convert = std::string(kConverter) + " -q -w -i '" + dir + "/x.log' -o '" + dir +
                              "/x.rawlog' > /dev/null 2>&1";
  ASSERT_EQ(std::system(convert.c_str()), 0) << convert;
  ReplayCarmen(gz, dir + "/replay.rawlog", dir + "/replay.truth", 1, SimulatorConfig());

  TopoSlamInputs in;
  in.rawlog = dir + "/x.rawlog";
  in.truth = dir + "/replay.truth";
  const TopoSlamRunResult run =
      RunTopoSlam(LoadConfig(test::SourceDir() + "/apps/topo-slam/topo-slam.ini"), in);
  std::string said;
  for (const std::string& w : run.warnings) said += w + "\n";
  EXPECT_EQ(said.find("aperture") != std::string::npos, floors.aperture_wrong) << said;
  EXPECT_NE(said.find("stamped alike"), std::string::npos) << said;
  ASSERT_TRUE(run.summary.evaluation);
  const LoopClosureEvaluation& l = run.summary.evaluation->loop_closure;
  ASSERT_TRUE(l.recall && l.false_merge_rate && l.nodes_per_place) << name;
  ::testing::Test::RecordProperty(name + " recognised", l.recognised);
  ::testing::Test::RecordProperty(name + " true revisits", l.true_revisits);
  ::testing::Test::RecordProperty(name + " false merges", l.false_merges);
  EXPECT_GT(l.true_revisits, 8) << name;
  EXPECT_GE(*l.recall, floors.recall) << name << ": " << l.recognised << " of " << l.true_revisits;
  EXPECT_LE(*l.false_merge_rate, 0.01) << name << ": " << l.false_merges << " of " << l.merges;
  EXPECT_LE(*l.nodes_per_place, 1.3) << name;
  mrpt::system::deleteFilesInDirectory(dir, true);
}

INSTANTIATE_TEST_SUITE_P(SharedLogs, ConvertedCarmenLoops,
                         ::testing::Values(Floors{"intel", 0.90, true}, Floors{"aces", 0.80, true},
                                           Floors{"freiburg-101", 0.90, false},
                                           Floors{"orebro", 0.85, true}),
                         [](const auto& info) {
                           std::string n = info.param.log;
                           for (char& c : n)
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

}  // namespace
}  // namespace fp
