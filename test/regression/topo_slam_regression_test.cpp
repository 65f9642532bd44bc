// topo-slam end to end on the project's own small office (datasets/small_office): a simulated
// tour with revisits is mapped from scratch, then a second tour of the same building, in another
// room order and with people walking by, is localized globally in that map from a uniform
// belief (a kidnapped robot). Figures measured with seed 1 are in the comments; thresholds
// leave room for noise but fail if mapping or localization gets clearly worse.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "fp/pipeline/config.h"
#include "fp/pipeline/topo_slam_run.h"
#include "fp/report/loop_closure_evaluation.h"
#include "fp/simulation/simulation.h"
#include "fp/slam/map_io.h"
#include "fp/test/small_office.h"
#include "fp/test/source_dir.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

std::string Simulate(const std::string& name, const std::string& room_ids, int people) {
  const std::string base = test::TempPath(name);
  FloorplanRequest r = test::SmallOfficeRequest("path", base);
  r.room_ids = room_ids;
  r.people = people;
  r.seed = 1;
  SimulateFloorplan(r, SimulatorConfig());
  return base;
}

TEST(TopoSlamRegression, MapsTheSmallOfficeThenLocalizesAKidnappedRobotInIt) {
  const Config cfg = LoadConfig(test::SourceDir() + "/apps/topo-slam/topo-slam.ini");
  const std::string tour = Simulate("office_tour", "", 0);
  TopoSlamInputs in;
  in.rawlog = tour + ".rawlog";
  in.truth = tour + ".truth";
  const TopoSlamRunResult mapped = RunTopoSlam(cfg, in);
  // Measured: 50 events, 13 nodes, 12 edges, 0 loop closures (the tour goes back along its own
  // way, so its places form no cycle and a recognised revisit adds no edge), accuracy 100 %,
  // purity 100 %; 21 of 24 true revisits recognised, no false merge, 0.81 nodes per place.
  // (Before [localization] fingerprint_evidence_features: 15 nodes, 17 edges, 3 loop
  // closures, 19 of 24.)
  const SlamEvaluation& m = *mapped.summary.evaluation;
  EXPECT_GE(mapped.summary.events, 40);
  const LoopClosureEvaluation closing = EvaluateLoopClosures(mapped.trace);
  EXPECT_GE(closing.true_revisits, 15);
  EXPECT_GE(closing.recall.value_or(0.0), 0.8);
  EXPECT_EQ(closing.false_merges, 0);
  EXPECT_LE(closing.nodes_per_place.value_or(9.0), 1.0);
  EXPECT_LT(mapped.map.size(), static_cast<std::size_t>(mapped.summary.events));
  EXPECT_GE(m.revisit_events, 8);
  EXPECT_GE(m.revisit_accuracy, 0.85);
  EXPECT_GE(m.node_purity, 0.9);

  // The map survives its file.
  const std::string map_path = test::TempPath("office.map");
  WriteMapFile(map_path, mapped.map);
  TopoSlamInputs loc;
  loc.initial = ReadMapFile(map_path);
  loc.mapping = false;
  const std::string other = Simulate("office_tour_2", "5,6,1,4,3,2", 2);
  loc.rawlog = other + ".rawlog";
  loc.truth = other + ".truth";
  const TopoSlamRunResult localized = RunTopoSlam(cfg, loc);
  // Measured: 37 events, accuracy 91.9 %, converged after 3 events, no map writes.
  const SlamEvaluation& l = *localized.summary.evaluation;
  EXPECT_EQ(localized.summary.map_writes, 0);
  EXPECT_EQ(localized.map.size(), mapped.map.size());
  ASSERT_TRUE(l.events_to_converge.has_value());
  EXPECT_LE(*l.events_to_converge, 6);
  EXPECT_GE(l.accuracy, 0.8);
  for (const std::string& f :
       {tour + ".rawlog", tour + ".truth", other + ".rawlog", other + ".truth", map_path}) {
    std::remove(f.c_str());
  }
}

}  // namespace
}  // namespace fp
