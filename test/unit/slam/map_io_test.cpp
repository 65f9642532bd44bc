#include "fp/slam/map_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/test/hand_made_maps.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

// The three-node line with places, doors, truth, visits and an awkward pose on its nodes.
TopoMap SampleMap() {
  TopoMap map = test::ThreeNodeLine();
  map.node(0).place = {PlaceType::kRoom, {{DoorState::kOpen, Direction::kFront}}};
  map.node(1).place = {
      PlaceType::kTIntersection,
      {{DoorState::kClosed, Direction::kLeft}, {DoorState::kPartlyOpenRight, Direction::kBehind}}};
  map.node(1).truth_poses = {{1.5, -2.25, 0.1}, {1.7, -2.0, 0.2}};
  map.node(1).truth_rooms = {3, -1};
  map.node(2).visits = 4;
  map.node(2).pose = {1e-9, 12.5, -3.0};
  map.node(2).driven_m = 37.25;
  map.node(0).scan = {{1.25, -0.5}, {-3.125, 2.0}, {0.001, 7.5}};
  return map;
}

void ExpectMapError(const std::string& content, const std::string& reason) {
  try {
    ParseMap(content, "bad.map");
    FAIL() << "no error for: " << content;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.map"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(MapIo, RoundTripsThroughItsFile) {
  const TopoMap map = SampleMap();
  const std::string path = test::TempPath("topo_map_test.map");
  WriteMapFile(path, map);
  const TopoMap back = ReadMapFile(path);
  EXPECT_EQ(FormatMap(back), FormatMap(map));
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back.node(1).place, map.node(1).place);
  EXPECT_EQ(back.node(1).fingerprint.Unpack(), map.node(1).fingerprint.Unpack());
  EXPECT_EQ(back.node(1).truth_rooms, map.node(1).truth_rooms);
  ASSERT_EQ(back.edges().size(), 2u);
  EXPECT_DOUBLE_EQ(back.edges()[1].distance, 2.0);
  // The scan (to the millimetre) and the distance driven, which the scan check and the drift
  // bound use.
  ASSERT_EQ(back.node(0).scan.size(), 3u);
  EXPECT_DOUBLE_EQ(back.node(0).scan[1].x, -3.125);
  EXPECT_DOUBLE_EQ(back.node(0).scan[2].x, 0.001);
  EXPECT_DOUBLE_EQ(back.node(0).scan[2].y, 7.5);
  EXPECT_TRUE(back.node(1).scan.empty());
  EXPECT_DOUBLE_EQ(back.node(2).driven_m, 37.25);
  std::remove(path.c_str());
}

TEST(MapIo, ReadsMapsWrittenBeforeScansAndDrivenDistances) {
  // A file of the first format version without the later 'scan' line and 'driven' field.
  const TopoMap map = ParseMap(
      "fp-topomap 1\nnode id=0 type=room doors=none visits=1 pose=1,2,0\n"
      "fingerprint symbols=c u=0.9 bearing=0.5 value=2\nend nodes=1 edges=0\n",
      "old.map");
  ASSERT_EQ(map.size(), 1u);
  EXPECT_TRUE(map.node(0).scan.empty());
  EXPECT_DOUBLE_EQ(map.node(0).driven_m, 0.0);
}

TEST(MapIo, CorruptOrTruncatedFilesFailClearlyAndLeaveTheFileIntact) {
  const std::string good = FormatMap(SampleMap());
  ExpectMapError(good.substr(0, good.size() / 2), "");
  ExpectMapError(good.substr(0, good.rfind("end")), "truncated");
  ExpectMapError("fp-topomap 2\nend nodes=0 edges=0\n", "version 2 is not supported");
  ExpectMapError("hello\n", "not a topological map");
  ExpectMapError("", "empty file");
  ExpectMapError("fp-topomap 1\nnode id=1 type=room doors=none visits=1 pose=0,0,0\n",
                 "node ids must be 0, 1");
  ExpectMapError("fp-topomap 1\nnode id=0 type=kitchen doors=none visits=1 pose=0,0,0\n",
                 "unknown place type");
  ExpectMapError("fp-topomap 1\nend nodes=1 edges=0\n", "counts do not match");
  ExpectMapError("fp-topomap 1\nedge from=0 to=1 odometry=0,0,0 distance=1 traversals=1\n",
                 "does not join two distinct nodes");
  ExpectMapError("fp-topomap 1\nscan points=1,2\n", "belongs after a node");
  ExpectMapError(
      "fp-topomap 1\nnode id=0 type=room doors=none visits=1 pose=0,0,0\n"
      "fingerprint symbols=c u=0.9 bearing=0.5 value=2\nscan points=1,2,3\n",
      "needs x,y pairs");
  ExpectMapError(
      "fp-topomap 1\nnode id=0 type=room doors=none visits=1 pose=0,0,0\n"
      "fingerprint symbols=c u=0.9 bearing=0.5 value=2\nscan points=1,x\n",
      "not a finite number");
  ExpectMapError(
      "fp-topomap 1\nnode id=0 type=room doors=none visits=1 pose=0,0,0\n"
      "fingerprint symbols=cv u=0.9,0.9 bearing=0.5,1 ring=0,1\n",
      "has a ring other than 0 (the camera's lower band or band layers): a map's nodes hold one "
      "ring");

  // A failed read changes nothing on disk; a failed write leaves the old file as it was.
  const std::string path = test::TempPath("topo_map_intact.map");
  WriteMapFile(path, SampleMap());
  const std::string before = ReadWholeFile(path);
  const std::string truncated = path + ".truncated";
  WriteFileAtomically(truncated, good.substr(0, good.size() - 10));
  EXPECT_THROW(ReadMapFile(truncated), Error);
  EXPECT_THROW(WriteMapFile("/nonexistent-dir/x.map", SampleMap()), Error);
  EXPECT_EQ(ReadWholeFile(path), before);
  std::remove(path.c_str());
  std::remove(truncated.c_str());
}

// A scan point far out is written whole (no fixed buffer cuts its hundreds of digits), and the
// file reads back.
TEST(MapIo, AHugeScanPointIsWrittenWhole) {
  TopoMap map = SampleMap();
  map.node(0).scan = {{1e300, -2.5}, {0.5, -1e300}};
  const TopoMap back = ParseMap(FormatMap(map), "huge.map");
  ASSERT_EQ(back.node(0).scan.size(), 2u);
  EXPECT_DOUBLE_EQ(back.node(0).scan[0].x, 1e300);
  EXPECT_DOUBLE_EQ(back.node(0).scan[1].y, -1e300);
}

// One edge per pair of nodes: a second one (either way round) is an error, not kept.
TEST(MapIo, ASecondEdgeBetweenTwoNodesIsAnError) {
  const std::string good = FormatMap(SampleMap());
  const std::string edges = "edge from=1 to=0 odometry=1,0,0 distance=1 traversals=1\n";
  std::string twice = good;
  twice.insert(twice.rfind("end"), edges);
  const auto at = twice.rfind("edges=");
  twice.replace(at, std::string::npos, "edges=3\n");
  ExpectMapError(twice, "a second edge between nodes 1 and 0");
}

}  // namespace
}  // namespace fp
