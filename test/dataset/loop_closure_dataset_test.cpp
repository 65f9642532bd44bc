// Loop closing and global localization on real laser logs and real plans (label "dataset"):
// the figures of the loop-closure issue, with the definitions of report.json
// (loop_closure_evaluation.h, mapped_ground_evaluation.h). The floors are the targets
// where topo-slam meets them, else just under the figure measured when this was written; the
// measured figures are in the comments (docs/results.md "Loop closing on the real logs and plans").
#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>
#include <zlib.h>

#include <string>
#include <utility>

#include "fp/common/atomic_file.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/topo_slam_run.h"
#include "fp/simulation/simulation.h"
#include "fp/slam/map_io.h"
#include "fp/test/source_dir.h"
#include "shared_plan_tour.h"

namespace fp {
namespace {

Config TopoSlamConfig() {
  return LoadConfig(test::SourceDir() + "/apps/topo-slam/topo-slam.ini");
}

// Runs topo-slam on `rawlog` with its truth; mapping from scratch.
TopoSlamRunResult Map(const Config& cfg, const std::string& rawlog, const std::string& truth) {
  TopoSlamInputs in;
  in.rawlog = rawlog;
  in.truth = truth;
  return RunTopoSlam(cfg, in);
}

// The loop-closure issue's targets: >= 80 % of true revisits recognised, <= 1 % false merges,
// <= 1.3 nodes per distinct true place.
void ExpectLoopsClosed(const TopoSlamRunResult& run, const std::string& what) {
  ASSERT_TRUE(run.summary.evaluation) << what;
  const LoopClosureEvaluation& l = run.summary.evaluation->loop_closure;
  ASSERT_TRUE(l.recall && l.false_merge_rate && l.nodes_per_place) << what;
  ::testing::Test::RecordProperty(what + " recognised", l.recognised);
  ::testing::Test::RecordProperty(what + " false merges", l.false_merges);
  EXPECT_GT(l.true_revisits, 8) << what;  // a log that revisits little would prove nothing
  EXPECT_GE(*l.recall, 0.80) << what << ": " << l.recognised << " of " << l.true_revisits;
  EXPECT_LE(*l.false_merge_rate, 0.01) << what << ": " << l.false_merges << " of " << l.merges;
  EXPECT_LE(*l.nodes_per_place, 1.3) << what;
}

// A CARMEN log replayed as `fp-simulate --carmen LOG --seed SEED` does.
void Replay(const std::string& log, const std::string& rawlog, const std::string& truth,
            int seed = 1) {
  ASSERT_TRUE(mrpt::system::fileExists(log)) << log;
  ReplayCarmen(log, rawlog, truth, seed, SimulatorConfig());
}

class CarmenLoops : public ::testing::TestWithParam<const char*> {};

// The intel replay with odometry-noise seed 4, where one missed revisit used to start a parallel
// copy of a corridor that nothing rejoined (91/141 recognised, 2 false merges). Measured with
// re-framing: 129/141, 0 of 132 merges false, 0.86 nodes per place.
TEST(CarmenLoopsOtherNoise, IntelWithSeed4) {
  const std::string dir = ScratchDir("intel_seed4");
  Replay(kShared + "/carmen/intel-corrected.log.gz", dir + "/r.rawlog", dir + "/r.truth", 4);
  ExpectLoopsClosed(Map(TopoSlamConfig(), dir + "/r.rawlog", dir + "/r.truth"), "intel seed 4");
  mrpt::system::deleteFilesInDirectory(dir, true);
}

// Measured: intel 136/145 recognised, 0 of 137 merges false, 0.81 nodes per place; aces 27/29,
// 0/27, 0.89; freiburg-101 31/31, 0/37, 0.72; orebro 17/20, 0/18, 0.96.
TEST_P(CarmenLoops, RecognisesRevisitsWithoutFalseMerges) {
  const std::string name = GetParam();
  const std::string dir = ScratchDir(name);
  Replay(kShared + "/carmen/" + name + "-corrected.log.gz", dir + "/r.rawlog", dir + "/r.truth");
  ExpectLoopsClosed(Map(TopoSlamConfig(), dir + "/r.rawlog", dir + "/r.truth"), name);
  mrpt::system::deleteFilesInDirectory(dir, true);
}

INSTANTIATE_TEST_SUITE_P(SharedLogs, CarmenLoops,
                         ::testing::Values("intel", "aces", "freiburg-101", "orebro"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

// A tour through a real plan with both lasers and the camera, then the lasers alone.
// Measured: office_a 45/51 recognised, 0/48 false, 0.81 nodes per place; lasers alone 45/51,
// 0/50, 0.80 (before [localization] fingerprint_evidence_features: 42/51, 0/42, 0.84 and
// 45/51, 0/51, 0.78).
TEST(PlanLoops, OfficeTourWithBothSensorsAndWithTheLasersAlone) {
  const std::string dir = ScratchDir("office_a");
  const FloorplanRequest r = SharedPlanTour("office_a", dir);
  ASSERT_TRUE(mrpt::system::fileExists(r.floorplan)) << r.floorplan;
  SimulateFloorplan(r, SimulatorConfig());
  Config cfg = TopoSlamConfig();
  ExpectLoopsClosed(Map(cfg, r.output, r.truth), "office_a, both sensors");
  cfg.extract.use_camera = false;
  ExpectLoopsClosed(Map(cfg, r.output, r.truth), "office_a, lasers alone");
  mrpt::system::deleteFilesInDirectory(dir, true);
}

// Tours with other odometry noise, both sensors, where the camera's long fingerprints made new
// nodes of revisits before they were tempered ([localization] fingerprint_evidence_features):
// office_a seed 2 40/52 recognised then, 46/52 now (0/52 false, 0.80 nodes per place; the
// lasers alone 48/52); lab_intel seed 4 32/45 then, 39/45 now (0/43, 0.84; lasers 40/45).
TEST(PlanLoops, ToursWithOtherNoiseAndBothSensors) {
  for (const auto& [plan, seed] : {std::pair<const char*, int>{"office_a", 2}, {"lab_intel", 4}}) {
    const std::string dir = ScratchDir(std::string(plan) + "_seed" + std::to_string(seed));
    FloorplanRequest r = SharedPlanTour(plan, dir);
    r.seed = seed;
    ASSERT_TRUE(mrpt::system::fileExists(r.floorplan)) << r.floorplan;
    SimulateFloorplan(r, SimulatorConfig());
    ExpectLoopsClosed(Map(TopoSlamConfig(), r.output, r.truth),
                      std::string(plan) + " seed " + std::to_string(seed) + ", both sensors");
    mrpt::system::deleteFilesInDirectory(dir, true);
  }
}

// SENA (MRPT's real corridor loop, real odometry, no ground truth): the loop closes and the map
// does not grow by a node per event. Measured: 46 events, 21 nodes, 1 loop closure (before
// scan matching and verification: 45 nodes, none).
TEST(RealRawlogLoops, SenaClosesItsLoop) {
  const std::string sena =
      "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
  ASSERT_TRUE(mrpt::system::fileExists(sena)) << sena;
  const TopoSlamRunResult run = Map(TopoSlamConfig(), sena, "");
  EXPECT_GE(run.summary.events, 40);
  EXPECT_GE(run.summary.loop_closures, 1);
  EXPECT_LE(run.map.size(), static_cast<std::size_t>(run.summary.events * 2 / 3));
}

// The text lines of a gzip file.
std::vector<std::string> LinesOfGz(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  EXPECT_NE(f, nullptr) << path;
  std::vector<std::string> lines;
  char buf[1 << 16];
  while (f && gzgets(f, buf, sizeof buf)) lines.emplace_back(buf);
  if (f) gzclose(f);
  return lines;
}

// The first half of the intel log mapped, the second localized on that map from a uniform
// belief (mapping off), as the issue splits it: by lines, the header (# and PARAM lines) kept
// in both. Measured (noise seed 1): 112 events, 82 on mapped ground from the first one on,
// converged 5 events after, then 97.4 % right (76 of 78); seed 2, where a wrong first anchor
// used to leave it 5.8 % right: 6 events, 97.4 % (4 and 5 events, 97.5 %, before keyframes). Before
// the loaded map's scan fits were shared with its nearest nodes (share_map_scan_fits): 92.4 %
// and 93.6 %.
void ExpectGlobalLocalizationOnIntelHalves(int seed, int max_events_to_converge) {
  const std::vector<std::string> lines = LinesOfGz(kShared + "/carmen/intel-corrected.log.gz");
  ASSERT_GT(lines.size(), 1000u);
  std::string header, first, second;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool is_header = lines[i][0] == '#' || lines[i].rfind("PARAM", 0) == 0;
    if (is_header) header += lines[i];
    (i < lines.size() / 2 ? first : second) += is_header ? "" : lines[i];
  }
  const std::string dir = ScratchDir("intel_halves_" + std::to_string(seed));
  WriteFileAtomically(dir + "/first.log", header + first);
  WriteFileAtomically(dir + "/second.log", header + second);
  Replay(dir + "/first.log", dir + "/first.rawlog", dir + "/first.truth", seed);
  Replay(dir + "/second.log", dir + "/second.rawlog", dir + "/second.truth", seed);
  const Config cfg = TopoSlamConfig();
  const TopoSlamRunResult mapped = Map(cfg, dir + "/first.rawlog", dir + "/first.truth");
  WriteMapFile(dir + "/first.map", mapped.map);  // through the file, as --map-out/--map-in

  TopoSlamInputs loc;
  loc.rawlog = dir + "/second.rawlog";
  loc.truth = dir + "/second.truth";
  loc.initial = ReadMapFile(dir + "/first.map");
  loc.mapping = false;
  const TopoSlamRunResult run = RunTopoSlam(cfg, loc);
  ASSERT_TRUE(run.summary.evaluation);
  const MappedGroundEvaluation& g = run.summary.evaluation->mapped_ground;
  EXPECT_EQ(run.summary.map_writes, 0);
  EXPECT_GT(g.events_on_ground, run.summary.events / 2);
  ASSERT_TRUE(g.events_to_converge.has_value());
  EXPECT_LE(*g.events_to_converge, max_events_to_converge);
  ASSERT_TRUE(g.accuracy_after_convergence.has_value());
  ::testing::Test::RecordProperty("events_to_converge", *g.events_to_converge);
  ::testing::Test::RecordProperty("correct_after_convergence", g.correct_after_convergence);
  ::testing::Test::RecordProperty("events_after_convergence", g.events_after_convergence);
  // A loaded map's anchor is dropped after a few contradicting events (LocalizationOptions'
  // anchoring): that lets a kidnapped robot find itself again, at the price of a few events
  // right after a drop that are spread over the map instead of sure of their node.
  EXPECT_GE(*g.accuracy_after_convergence, 0.94)
      << g.correct_after_convergence << " of " << g.events_after_convergence;
  mrpt::system::deleteFilesInDirectory(dir, true);
}

TEST(GlobalLocalization, SecondHalfOfIntelOnAMapOfTheFirst) {
  ExpectGlobalLocalizationOnIntelHalves(1, 5);
}

// Seed 2 converged in 5 events before the scan odometry aligned with keyframes, in 6 after: the
// first events' beliefs there hang on the odometry's last centimetres (seed 5 took 6 either way).
TEST(GlobalLocalization, SecondHalfOfIntelOnAMapOfTheFirstWithOtherOdometryNoise) {
  ExpectGlobalLocalizationOnIntelHalves(2, 6);
}

}  // namespace
}  // namespace fp
