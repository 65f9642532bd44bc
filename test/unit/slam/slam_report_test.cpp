#include "fp/slam/slam_report.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

namespace fp {
namespace {

TEST(SlamReport, TraceReportAndPictures) {
  TopoMap map;
  for (int i = 0; i < 3; ++i) {
    MapNode n;
    n.fingerprint = FingerprintFromSymbols("ccv");
    n.pose = {1.0 * i, 0.5 * i, 0};
    n.place.type = i == 1 ? PlaceType::kCorridor : PlaceType::kRoom;
    n.truth_poses = {{2.0 * i, 0, 0}};
    n.truth_rooms = {i};
    map.AddNode(n);
  }
  map.AddTraversal(0, 1, {1, 0.5, 0});
  std::vector<EventOutcome> trace(3);
  for (int i = 0; i < 3; ++i) {
    trace[i].event = i;
    trace[i].best_node = i;
    trace[i].best_belief = 0.9;
    trace[i].entropy = 0.2 * i;
    trace[i].truth = TruthRecord{1.0 * i, {2.0 * i, 0, 0}, i, i};
  }
  trace[2].truth.reset();
  const std::string csv = FormatTraceCsv(trace);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find(",,,,\n"), std::string::npos);  // the event without truth

  SlamRunSummary s;
  s.events = 3;
  s.evaluation = EvaluateSlam(map, trace, 2.0, 0.5);
  s.timings = {{"matching", 0.25}};
  const std::string json = FormatSlamReportJson(map, s);
  for (const char* key :
       {"\"events\": 3", "\"nodes\": 3", "\"edges\": 1", "\"loop_closures\": 0", "\"accuracy\": 1",
        "\"node_purity\": 1", "\"events_to_converge\": 1", "\"matching\": 0.25"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  }
  EXPECT_NE(FormatSlamReportText(map, s).find("node purity 100.0 %"), std::string::npos);
  // Added keys: no event made a new node, so all (with a truth) are on known nodes; no event is
  // L = 5 events after another, so there is no revisit and no merge.
  for (const char* key : {"\"known_node_accuracy\": 1", "\"known_node_events\": 2",
                          "\"events_to_converge_on_known_node\": 1", "\"loop_closure\": {",
                          "\"true_revisits\": 0", "\"recall\": null", "\"false_merge_rate\": null",
                          "\"distinct_places\": 2", "\"nodes_per_place\": 0", "\"lag_events\": 5",
                          "\"revisit_radius_m\": 1.5", "\"node_radius_m\": 3"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  }

  for (const std::string& png : {RenderMapPng(map, trace), RenderEntropyPng(trace, 0.5)}) {
    const std::vector<uchar> bytes(png.begin(), png.end());
    const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty());
    EXPECT_GT(img.cols, 400);
  }
}

// A revisit recognised, one missed: the loop-closing lines of report.txt say so in words.
TEST(SlamReport, LoopClosingInWords) {
  TopoMap map;
  std::vector<EventOutcome> trace;
  for (int i = 0; i < 7; ++i) {
    EventOutcome o;
    o.event = i;
    o.new_node = i != 5;
    o.best_node = i == 5 ? 0 : static_cast<int>(map.size());
    const double x = i == 5 ? 0.5 : i == 6 ? 2.3 : 2.0 * i;  // 5 and 6 come back to 0 and 1
    o.truth = TruthRecord{1.0 * i, {x, 0, 0}, -1, -1};
    if (o.new_node) {
      MapNode n;
      n.truth_poses = {o.truth->pose};
      map.AddNode(n);
    } else {
      map.node(0).truth_poses.push_back(o.truth->pose);
    }
    trace.push_back(o);
  }
  SlamRunSummary s;
  s.events = 7;
  s.evaluation = EvaluateSlam(map, trace, 2.0, 0.5);
  const std::string text = FormatSlamReportText(map, s);
  for (const char* line :
       {"  on known nodes (events that made no node) 100.0 % (1 of 1)\n",
        "  converged on a known node after 6 events\n",
        "  loop closing, against events at least 5 events back:\n",
        "    true revisits (within 1.5 m of one) 2, recognised 1 (50.0 %: merged into a node that "
        "holds one within 3.0 m)\n",
        "    merges (into a node that holds one) 1, false 0 (0.0 %: all it holds farther than 3.0 "
        "m)\n",
        "    distinct true places (leaders 1.5 m apart) 5: 1.20 new nodes per place (6 new "
        "nodes)\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  }
}

// Pixels of exactly the loop-closure colour (slam_plots.cpp).
int LoopClosurePixels(const std::string& png) {
  const std::vector<uchar> bytes(png.begin(), png.end());
  const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
  int n = 0;
  for (auto it = img.begin<cv::Vec3b>(); it != img.end<cv::Vec3b>(); ++it) {
    n += *it == cv::Vec3b(40, 40, 40) ? 1 : 0;
  }
  return n;
}

// Three nodes in a line, 0 - 1 - 2; the robot, sure at node 2, comes back to node 0: the
// closing edge 2 → 0 and a ring at node 0 are drawn in the loop-closure colour, in both panels.
TEST(SlamReport, MapMarksLoopClosures) {
  TopoMap map;
  for (int i = 0; i < 3; ++i) {
    MapNode n;
    n.pose = {10.0 * i, 10.0 * (i % 2), 0};
    n.truth_poses = {n.pose};
    map.AddNode(n);
  }
  map.AddTraversal(0, 1, {});
  map.AddTraversal(1, 2, {});
  std::vector<EventOutcome> trace(4);
  for (int i = 0; i < 4; ++i) {
    trace[i].event = i;
    trace[i].best_node = i % 3;
    trace[i].map_written = true;
    trace[i].truth = TruthRecord{1.0 * i, map.node(i % 3).pose, -1, -1};
  }
  const int without = LoopClosurePixels(RenderMapPng(map, trace));
  trace[3].loop_closure = true;
  const int rings = LoopClosurePixels(RenderMapPng(map, trace));  // the edge not in the map
  map.AddTraversal(2, 0, {});
  const int with_edge = LoopClosurePixels(RenderMapPng(map, trace));
  EXPECT_EQ(without, 0);
  EXPECT_GT(rings, 50);
  EXPECT_GT(with_edge, rings + 1000);  // 2 px wide, 540 px long in each panel
}

}  // namespace
}  // namespace fp
