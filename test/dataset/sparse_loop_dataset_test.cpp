// The sparse loop (align_nodes = plausible, topo_slam.h "At scale") against the dense one
// (align_nodes = all, every node aligned at every event) on real data (label "dataset"): the
// same decisions at every event — believed node, map writes, new nodes, loop closures — and the
// same belief wherever the dense one is above the floor (the trace prints it to 6 digits), while
// the sparse loop aligns only a share of the nodes. Measured on every shared log and plan path
// (both sensor sets) and the intel halves, seeds 1–5: the same decisions everywhere (seed 1
// again since the scan odometry's keyframes: the same).
#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <cmath>
#include <string>

#include "fp/pipeline/config.h"
#include "fp/pipeline/topo_slam_run.h"
#include "fp/simulation/simulation.h"
#include "fp/test/source_dir.h"
#include "shared_plan_tour.h"

namespace fp {
namespace {

TopoSlamRunResult Run(NodeAlignment alignment, const std::string& rawlog,
                      const std::string& truth) {
  Config cfg = LoadConfig(test::SourceDir() + "/apps/topo-slam/topo-slam.ini");
  cfg.localization.search.align_nodes = alignment;
  TopoSlamInputs in;
  in.rawlog = rawlog;
  in.truth = truth;
  return RunTopoSlam(cfg, in);
}

void ExpectTheDenseTrace(const std::string& rawlog, const std::string& truth) {
  const TopoSlamRunResult dense = Run(NodeAlignment::kAll, rawlog, truth);
  const TopoSlamRunResult sparse = Run(NodeAlignment::kPlausible, rawlog, truth);
  ASSERT_EQ(dense.trace.size(), sparse.trace.size());
  ASSERT_GT(dense.map.size(), 70u);  // more nodes than the new-place sample: the loops differ
  for (std::size_t i = 0; i < dense.trace.size(); ++i) {
    const EventOutcome& d = dense.trace[i];
    const EventOutcome& s = sparse.trace[i];
    ASSERT_EQ(d.best_node, s.best_node) << "event " << i;
    ASSERT_EQ(d.new_node, s.new_node) << "event " << i;
    ASSERT_EQ(d.map_written, s.map_written) << "event " << i;
    ASSERT_EQ(d.loop_closure, s.loop_closure) << "event " << i;
    EXPECT_NEAR(d.best_belief, s.best_belief, 1e-4) << "event " << i;
    EXPECT_NEAR(d.entropy, s.entropy, 1e-4) << "event " << i;
    EXPECT_EQ(d.best_cost, s.best_cost) << "event " << i;
  }
  EXPECT_EQ(dense.map.size(), sparse.map.size());
  EXPECT_EQ(dense.summary.loop_closures, sparse.summary.loop_closures);
}

// The aces replay: 152 events, 102 nodes.
TEST(SparseLoop, GivesTheDenseTraceOnTheAcesReplay) {
  const std::string dir = ScratchDir("sparse_aces");
  const std::string log = kShared + "/carmen/aces-corrected.log.gz";
  ASSERT_TRUE(mrpt::system::fileExists(log)) << log;
  ReplayCarmen(log, dir + "/r.rawlog", dir + "/r.truth", 1, SimulatorConfig());
  ExpectTheDenseTrace(dir + "/r.rawlog", dir + "/r.truth");
  mrpt::system::deleteFilesInDirectory(dir, true);
}

// A tour through office_a with both lasers and the camera: 216 events, 92 nodes.
TEST(SparseLoop, GivesTheDenseTraceOnAnOfficeTour) {
  const std::string dir = ScratchDir("sparse_office_a");
  const FloorplanRequest r = SharedPlanTour("office_a", dir);
  ASSERT_TRUE(mrpt::system::fileExists(r.floorplan)) << r.floorplan;
  SimulateFloorplan(r, SimulatorConfig());
  ExpectTheDenseTrace(r.output, r.truth);
  mrpt::system::deleteFilesInDirectory(dir, true);
}

}  // namespace
}  // namespace fp
