// The place type from one 180° laser (place_topology.h, a part view) on a real one-laser log:
// told where the half view tells it, "unknown" where it does not, never every place a room as
// when the unseen half read as open space. The aces replay is a building of corridors: at least
// a quarter of its nodes corridors, at most half rooms, some unknown.
#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <map>
#include <string>

#include "fp/pipeline/config.h"
#include "fp/pipeline/topo_slam_run.h"
#include "fp/simulation/simulation.h"
#include "fp/test/source_dir.h"
#include "shared_plan_tour.h"

namespace fp {
namespace {

std::map<PlaceType, int> NodeTypes(const TopoSlamRunResult& run) {
  std::map<PlaceType, int> count;
  for (const auto& node : run.map.nodes()) ++count[node.place.type];
  return count;
}

Config Defaults() {
  return LoadConfig(test::SourceDir() + "/apps/topo-slam/topo-slam.ini");
}

TEST(OneLaserPlaceTypes, CorridorsOfARealBuildingAreToldAndTheRestIsNotAllRooms) {
  const std::string dir = ScratchDir("one_laser_types_aces");
  const std::string log = kShared + "/carmen/aces-corrected.log.gz";
  ASSERT_TRUE(mrpt::system::fileExists(log)) << log;
  ReplayCarmen(log, dir + "/r.rawlog", dir + "/r.truth", 1, SimulatorConfig());
  TopoSlamInputs in;
  in.rawlog = dir + "/r.rawlog";
  const TopoSlamRunResult run = RunTopoSlam(Defaults(), in);
  std::map<PlaceType, int> types = NodeTypes(run);
  const int nodes = static_cast<int>(run.map.size());
  ASSERT_GT(nodes, 50);
  ::testing::Test::RecordProperty("corridors", types[PlaceType::kCorridor]);
  ::testing::Test::RecordProperty("rooms", types[PlaceType::kRoom]);
  ::testing::Test::RecordProperty("unknown", types[PlaceType::kUnknown]);
  EXPECT_GE(types[PlaceType::kCorridor], nodes / 4);
  EXPECT_LE(types[PlaceType::kRoom], nodes / 2);
  EXPECT_GT(types[PlaceType::kUnknown], 0);
  mrpt::system::deleteFilesInDirectory(dir, true);
}

}  // namespace
}  // namespace fp
