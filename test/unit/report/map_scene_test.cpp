#include "fp/report/map_scene.h"

#include <gtest/gtest.h>

#include <mrpt/opengl/CAxis.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CSphere.h>
#include <mrpt/system/filesystem.h>

#include "fp/common/error.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

using mrpt::opengl::CSetOfLines;
using mrpt::opengl::CSetOfObjects;
using mrpt::opengl::CSphere;

// A square loop of four nodes, the last edge closing it, with truth offset from the odometry.
struct LoopRun {
  TopoMap map;
  std::vector<EventOutcome> trace;
  LoopRun() {
    const double xy[4][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    for (int i = 0; i < 4; ++i) {
      MapNode n;
      n.fingerprint = PackedFingerprint(FingerprintFromSymbols("cv"));
      n.pose = {xy[i][0], xy[i][1], 0};
      n.place.type = i == 0 ? PlaceType::kRoom : PlaceType::kCorridor;
      n.truth_poses = {{xy[i][0] + 100, xy[i][1] - 50, 0}};
      map.AddNode(n);
    }
    for (int i = 0; i < 3; ++i) map.AddTraversal(i, i + 1, {4, 0, 0});
    map.AddTraversal(3, 0, {4, 0, 0});
    for (int i = 0; i < 5; ++i) {
      EventOutcome o;
      o.event = i;
      o.best_node = i % 4;
      o.map_written = true;
      o.new_node = i < 4;
      o.loop_closure = i == 4;
      o.truth = TruthRecord{1.0 * i, {xy[i % 4][0] + 100, xy[i % 4][1] - 50, 0}, -1, -1};
      trace.push_back(o);
    }
  }
};

template <typename T>
std::shared_ptr<T> Get(CSetOfObjects& set, const std::string& name) {
  return std::dynamic_pointer_cast<T>(set.getByName(name));
}

int CountSpheres(const CSetOfObjects& set) {
  int n = 0;
  for (const auto& o : set) n += std::dynamic_pointer_cast<CSphere>(o) ? 1 : 0;
  return n;
}

TEST(MapScene, LoadsBackWithItsNodesEdgesLoopClosuresAndTruth) {
  const LoopRun run;
  const std::string path = test::TempPath("file.3Dscene");
  WriteMapScene(path, run.map, run.trace);
  mrpt::opengl::COpenGLScene scene;
  ASSERT_TRUE(scene.loadFromFile(path));

  const auto map = std::dynamic_pointer_cast<CSetOfObjects>(scene.getByName("map"));
  ASSERT_TRUE(map);
  EXPECT_EQ(CountSpheres(*map), 4);
  const auto room = Get<CSphere>(*map, "node 0");
  ASSERT_TRUE(room);
  EXPECT_NEAR(room->getPose().y, 0.0, 1e-6);
  EXPECT_NE(room->getColor_u8().R, room->getColor_u8().B);  // coloured by type, not grey
  const auto corridor = Get<CSphere>(*map, "node 2");
  ASSERT_TRUE(corridor);
  EXPECT_NEAR(corridor->getPose().x, 4.0, 1e-6);
  EXPECT_NE(room->getColor_u8(), corridor->getColor_u8());
  const auto edges = Get<CSetOfLines>(*map, "edges");
  ASSERT_TRUE(edges);
  EXPECT_EQ(edges->getLineCount(), 4u);
  const auto loops = Get<CSetOfLines>(*map, "loop closures");
  ASSERT_TRUE(loops);
  EXPECT_EQ(loops->getLineCount(), 1u);  // 3 → 0
  EXPECT_TRUE(Get<mrpt::opengl::CAxis>(*map, "axes"));

  const auto truth = std::dynamic_pointer_cast<CSetOfObjects>(scene.getByName("truth"));
  ASSERT_TRUE(truth);
  EXPECT_EQ(CountSpheres(*truth), 4);
  const auto trajectory = Get<CSetOfLines>(*truth, "trajectory");
  ASSERT_TRUE(trajectory);
  EXPECT_EQ(trajectory->getLineCount(), 4u);  // 5 events
  // Beside the map, not on it: its left edge past the map's right edge.
  EXPECT_GT(truth->getPose().x + 100.0, 4.0);
  EXPECT_LT(std::abs(truth->getPose().x + 100.0 - 4.0), 20.0);
}

TEST(MapScene, AFailedWriteIsAnErrorNamingThePath) {
  // COpenGLScene::saveToFile reports success on a full disk; the scene's writes are checked.
  const LoopRun run;
  try {
    WriteMapScene("/dev/full", run.map, run.trace);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/full: write failed (No space left on device)");
  }
}

TEST(MapScene, WithoutTruthOnlyTheMap) {
  LoopRun run;
  for (auto& o : run.trace) o.truth.reset();
  const std::string path = test::TempPath("file.3Dscene");
  WriteMapScene(path, run.map, run.trace);
  mrpt::opengl::COpenGLScene scene;
  ASSERT_TRUE(scene.loadFromFile(path));
  EXPECT_TRUE(scene.getByName("map"));
  EXPECT_FALSE(scene.getByName("truth"));
}

TEST(MapScene, AnUnwritableFolderIsAnErrorNamingThePath) {
  const LoopRun run;
  const std::string path = "/nonexistent-folder-fp/map.3Dscene";
  try {
    WriteMapScene(path, run.map, run.trace);
    FAIL() << "no error";
  } catch (const Error& e) {
    // The folder is checked before anything is written.
    EXPECT_EQ(std::string(e.what()),
              path + ": cannot write: folder /nonexistent-folder-fp does not exist");
  }
}

}  // namespace
}  // namespace fp
