#include "fp/report/slam_report.h"
#include "fp/report/chart.h"
#include "fp/report/slam_plots.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace fp {
namespace {

TEST(SlamReport, TraceReportAndPictures) {
  TopoMap map;
  for (int i = 0; i < 3; ++i) {
    MapNode n;
    n.fingerprint = PackedFingerprint(FingerprintFromSymbols("ccv"));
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
    trace[i].new_place_belief = 0.25 * i;
    trace[i].truth = TruthRecord{1.0 * i, {2.0 * i, 0, 0}, i, i};
  }
  trace[2].truth.reset();
  const std::string csv = FormatTraceCsv(trace);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  // The column added last keeps the earlier ones in their places.
  EXPECT_EQ(csv.find("truth_x,truth_y,truth_phi,truth_room,new_place_belief\n"), 98u) << csv;
  EXPECT_NE(csv.find(",2.0000,0.0000,0.00000,1,0.25\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",,,,0.5\n"), std::string::npos) << csv;  // the event without truth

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
        "    revisits missed: 1 made a new node, 0 took a node within 3.0 m that only the last 4 "
        "events hold (turned round)\n",
        "    merges (into a node that holds one) 1, false 0 (0.0 %: all it holds farther than 3.0 "
        "m)\n",
        "    distinct true places (leaders 1.5 m apart) 5: 1.20 new nodes per place (6 new "
        "nodes)\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  }
}

cv::Mat Decode(const std::string& png) {
  const std::vector<uchar> bytes(png.begin(), png.end());
  return cv::imdecode(bytes, cv::IMREAD_COLOR);
}

// Pixels within `tolerance` (per channel) of `bgr` in `img`, above its last `skip_bottom` rows.
int PixelsOf(const cv::Mat& img, const cv::Vec3b& bgr, int tolerance = 0, int skip_bottom = 0) {
  int n = 0;
  for (int r = 0; r < img.rows - skip_bottom; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const cv::Vec3b& p = img.at<cv::Vec3b>(r, c);
      bool near = true;
      for (int k = 0; k < 3; ++k) near = near && std::abs(p[k] - bgr[k]) <= tolerance;
      n += near ? 1 : 0;
    }
  }
  return n;
}

// Pixels of exactly the loop-closure colour (map_drawing.h) inside the map's panels (the
// legend shows it too, and the antialiased black text has pixels of every grey).
int LoopClosurePixels(const TopoMap& map, const std::vector<EventOutcome>& trace) {
  MapPictureInfo info;
  const cv::Mat img = Decode(RenderMapPng(map, trace, std::nullopt, "", &info));
  int n = PixelsOf(img(info.map_panel), cv::Vec3b(40, 40, 40));
  if (!info.truth_panel.empty()) n += PixelsOf(img(info.truth_panel), cv::Vec3b(40, 40, 40));
  return n;
}

bool Has(const std::vector<std::string>& labels, const std::string& label) {
  return std::find(labels.begin(), labels.end(), label) != labels.end();
}

// The pictures are not blank: every element the legend names is drawn, in its colour (BGR,
// slam_plots.cpp and map_drawing.h), and the axes carry tick labels (black text left of and
// below each chart).
TEST(SlamReport, PicturesShowTheirNodesTrajectoryAxesAndMarks) {
  TopoMap map;
  for (int i = 0; i < 4; ++i) {
    MapNode n;
    n.pose = {3.0 * i, 0.0, 0};
    n.place.type = i % 2 ? PlaceType::kCorridor : PlaceType::kRoom;
    n.truth_poses = {{3.0 * i, 1.0, 0}};
    map.AddNode(n);
  }
  for (int i = 0; i < 3; ++i) map.AddTraversal(i, i + 1, {3, 0, 0});
  std::vector<EventOutcome> trace(6);
  for (int i = 0; i < 6; ++i) {
    trace[i].event = i;
    trace[i].best_node = std::min(i, 3);
    trace[i].new_node = i < 4;
    trace[i].map_written = true;
    trace[i].entropy = 0.1 * i;
    trace[i].best_belief = 1.0 - 0.1 * i;
    trace[i].truth = TruthRecord{1.0 * i, {3.0 * std::min(i, 3), 1.0, 0}, -1, -1};
  }
  trace[5].loop_closure = true;
  MapPictureInfo info;
  const cv::Mat map_png = Decode(RenderMapPng(map, trace, std::nullopt, "runs/tour.rawlog", &info));
  const cv::Mat panels = map_png(cv::Rect(0, 0, map_png.cols, info.legend_area.y));
  EXPECT_GT(PixelsOf(panels, {0, 0, 200}), 60);           // room nodes, both panels
  EXPECT_GT(PixelsOf(panels, {200, 120, 0}), 60);         // corridor nodes
  EXPECT_GT(PixelsOf(panels, {160, 160, 160}, 30), 300);  // edges
  EXPECT_GT(PixelsOf(panels, {190, 190, 190}, 20), 200);  // the true trajectory
  // Tick labels: black text left of the left chart and below it.
  const cv::Rect& chart = info.map_panel;
  EXPECT_GT(PixelsOf(map_png(cv::Rect(0, chart.y, chart.x - 2, chart.height)), {0, 0, 0}, 60), 30);
  EXPECT_GT(PixelsOf(map_png(cv::Rect(chart.x, chart.y + chart.height + 2, chart.width, 20)),
                     {0, 0, 0}, 60),
            30);
  // The legend names the types in their colours, inside the picture.
  EXPECT_EQ(info.legend_area & cv::Rect(0, 0, map_png.cols, map_png.rows), info.legend_area);
  EXPECT_GT(PixelsOf(map_png(info.legend_area), {0, 0, 200}), 20);
  // The map is drawn in the truth's frame: its poses are the truth's shifted by 1 m.
  EXPECT_TRUE(info.fitted_to_truth);
  EXPECT_NEAR(info.fit_rms_m, 0.0, 1e-9);

  const std::vector<std::string> expected = {"corridor", "room", "edge", "loop closure",
                                             "true trajectory"};
  EXPECT_EQ(info.legend, expected);
  // Every node's id is drawn beside it (the nodes are far apart), in the ids' grey.
  ASSERT_EQ(info.node_labels.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(info.node_labels[i].first, i);
    EXPECT_GT(PixelsOf(map_png(info.node_labels[i].second), {70, 70, 70}, 40), 3) << i;
  }

  EntropyPictureInfo e;
  const cv::Mat entropy = Decode(RenderEntropyPng(trace, 0.25, "runs/tour.rawlog", &e));
  EXPECT_GT(PixelsOf(entropy(e.entropy_chart), {200, 0, 0}, 40), 100);    // H(b)
  EXPECT_GT(PixelsOf(entropy(e.entropy_chart), {0, 0, 200}), 400);        // α across the chart
  EXPECT_GT(PixelsOf(entropy(e.belief_chart), {0, 150, 0}, 40), 100);     // the best node's belief
  EXPECT_GE(PixelsOf(entropy(e.new_node_strip), {0, 140, 255}), 4 * 12);  // 4 new-node ticks
  EXPECT_GT(PixelsOf(entropy(e.loop_closure_strip), {40, 40, 40}), 20);   // the loop closure
  const cv::Rect& h = e.entropy_chart;
  EXPECT_GT(PixelsOf(entropy(cv::Rect(0, h.y, h.x - 2, h.height)), {0, 0, 0}, 60), 30);  // ticks
  EXPECT_TRUE(Has(e.legend, "new node"));
  EXPECT_TRUE(Has(e.legend, "loop closure"));
  EXPECT_EQ(e.legend_area & cv::Rect(0, 0, entropy.cols, entropy.rows), e.legend_area);
}

// The legend lists only what is drawn: no loop closure in a run with none, no type no node has;
// a legend wider than the picture wraps onto rows inside it.
TEST(SlamReport, LegendsListOnlyWhatIsDrawnAndAreNotCutOff) {
  TopoMap map;
  for (int i = 0; i < 2; ++i) {
    MapNode n;
    n.pose = {2.0 * i, 0.0, 0};
    n.place.type = i ? PlaceType::kUnknown : PlaceType::kTIntersection;
    map.AddNode(n);
  }
  std::vector<EventOutcome> trace(2);
  for (int i = 0; i < 2; ++i) trace[i].best_node = i, trace[i].new_node = true;
  MapPictureInfo info;
  const cv::Mat img = Decode(RenderMapPng(map, trace, std::nullopt, "", &info));
  const std::vector<std::string> expected = {"T", "type unknown"};
  EXPECT_EQ(info.legend, expected);  // no edge, no loop closure, no truth
  EXPECT_FALSE(info.fitted_to_truth);
  EXPECT_TRUE(info.truth_panel.empty());
  EntropyPictureInfo e;
  RenderEntropyPng(trace, 0.25, "", &e);
  EXPECT_TRUE(Has(e.legend, "new node"));
  EXPECT_FALSE(Has(e.legend, "loop closure"));

  const std::vector<LegendEntry> entries(8, {"a long legend entry", {0, 0, 200}});
  const int rows = LegendRows(entries, 600);
  EXPECT_GT(rows, 1);
  cv::Mat canvas(rows * kTextRow + 4, 600, CV_8UC3, cv::Scalar(255, 255, 255));
  EXPECT_EQ(DrawLegend(canvas, cv::Rect(0, 0, 600, rows * kTextRow), entries), rows);
  // Every row has its marks; the last column of pixels is left white (nothing cut at the edge).
  for (int r = 0; r < rows; ++r) {
    EXPECT_GT(PixelsOf(canvas(cv::Rect(0, r * kTextRow, 30, kTextRow)), {0, 0, 200}, 30), 10) << r;
  }
  EXPECT_EQ(PixelsOf(canvas(cv::Rect(599, 0, 1, canvas.rows)), {255, 255, 255}), canvas.rows);
}

// Under the truth the floor plan's walls lie where the truth frame puts them: a 1 m square of
// wall around the point where a node sits is drawn centred on that node.
TEST(SlamReport, FloorPlanUnderTheTruthIsInTheTruthFrame) {
  TopoMap map;
  MapNode n;
  n.truth_poses = {{4.5, 5.5, 0}};
  map.AddNode(n);
  std::vector<EventOutcome> trace(2);
  trace[0].best_node = trace[1].best_node = 0;
  trace[0].truth = TruthRecord{0, {0, 0, 0}, -1, -1};
  trace[1].truth = TruthRecord{1, {10, 10, 0}, -1, -1};
  // 10 cm pixels, origin at the bottom-left corner: cols 40..49 are x 4..5 m, rows 40..49
  // (of 100) are y 5..6 m.
  FloorPlanUnderlay plan{cv::Mat(100, 100, CV_8UC1, cv::Scalar(255)), 0.1};
  plan.image(cv::Rect(40, 40, 10, 10)).setTo(0);
  MapPictureInfo info;
  const cv::Mat img = Decode(RenderMapPng(map, trace, plan, "", &info));
  cv::Point2d walls(0, 0), node(0, 0);
  int nw = 0, nn = 0;
  const cv::Rect& truth = info.truth_panel;
  for (int r = truth.y; r < truth.y + truth.height; ++r) {
    for (int c = truth.x; c < truth.x + truth.width; ++c) {
      const cv::Vec3b& p = img.at<cv::Vec3b>(r, c);
      if (p == cv::Vec3b(150, 140, 130)) walls += cv::Point2d(c, r), ++nw;
      if (p == cv::Vec3b(120, 120, 120)) node += cv::Point2d(c, r), ++nn;  // unknown type
    }
  }
  ASSERT_GT(nw, 100);
  ASSERT_GT(nn, 10);
  walls /= nw;
  node /= nn;
  EXPECT_NEAR(walls.x, node.x, 2.0);
  EXPECT_NEAR(walls.y, node.y, 2.0);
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
  const int without = LoopClosurePixels(map, trace);
  trace[3].loop_closure = true;
  const int rings = LoopClosurePixels(map, trace);  // the edge not in the map
  map.AddTraversal(2, 0, {});
  const int with_edge = LoopClosurePixels(map, trace);
  EXPECT_EQ(without, 0);
  EXPECT_GT(rings, 50);
  EXPECT_GT(with_edge, rings + 1000);  // 2 px wide, hundreds of px long in each panel
}

}  // namespace
}  // namespace fp
