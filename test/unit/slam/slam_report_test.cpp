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

  for (const std::string& png : {RenderMapPng(map, trace), RenderEntropyPng(trace, 0.5)}) {
    const std::vector<uchar> bytes(png.begin(), png.end());
    const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty());
    EXPECT_GT(img.cols, 400);
  }
}

}  // namespace
}  // namespace fp
