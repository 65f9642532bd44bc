#include "fp/slam/map_graph.h"

#include <gtest/gtest.h>

#include <mrpt/graphs/CNetworkOfPoses.h>
#include <mrpt/system/filesystem.h>

#include "fp/common/error.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

// Three nodes, each edge driven once.
TopoMap Triangle() {
  TopoMap map;
  const double xy[3][2] = {{0, 0}, {3, 0}, {3, 2}};
  for (const auto& p : xy) {
    MapNode n;
    n.fingerprint = PackedFingerprint(FingerprintFromSymbols("cv"));
    n.pose = {p[0], p[1], 0.5};
    map.AddNode(n);
  }
  map.AddTraversal(0, 1, {3, 0, 0});
  map.AddTraversal(1, 2, {0, 2, 1.5});
  map.AddTraversal(2, 0, {-3, -2, 0});
  return map;
}

TEST(MapGraph, LoadsBackAsAnMrptPoseGraphWithTheNodesPosesAndTheEdgesOdometry) {
  const TopoMap map = Triangle();
  const std::string path = test::TempPath("file.graph");
  WriteMapGraph(path, map);

  mrpt::graphs::CNetworkOfPoses2D graph;
  graph.loadFromTextFile(path);
  ASSERT_EQ(graph.nodes.size(), 3u);
  EXPECT_NEAR(graph.nodes.at(2).x(), 3.0, 1e-9);
  EXPECT_NEAR(graph.nodes.at(2).y(), 2.0, 1e-9);
  EXPECT_NEAR(graph.nodes.at(2).phi(), 0.5, 1e-9);
  EXPECT_EQ(graph.edgeCount(), 3u);
  const auto& e12 = graph.getEdge(1, 2);
  EXPECT_NEAR(e12.y(), 2.0, 1e-9);
  EXPECT_NEAR(e12.phi(), 1.5, 1e-9);
  EXPECT_TRUE(graph.edgeExists(2, 0));
}

TEST(MapGraph, AFailedWriteIsAnErrorNamingThePath) {
  // saveToTextFile reports no failed write; the graph's writes are checked.
  try {
    WriteMapGraph("/dev/full", Triangle());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/full: write failed (No space left on device)");
  }
}

TEST(MapGraph, AnUnwritableFolderIsAnErrorNamingThePath) {
  const std::string path = "/nonexistent-folder-fp/map.graph";
  try {
    WriteMapGraph(path, TopoMap());
    FAIL() << "no error";
  } catch (const Error& e) {
    // The folder is checked before anything is written.
    EXPECT_EQ(std::string(e.what()),
              path + ": cannot write: folder /nonexistent-folder-fp does not exist");
  }
}

}  // namespace
}  // namespace fp
