// The two pictures of slam_plots.h, drawn with OpenCV on the charts of fp/report/chart.h.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "fp/common/error.h"
#include "fp/report/chart.h"
#include "fp/report/map_drawing.h"
#include "fp/report/node_truth.h"
#include "fp/report/slam_plots.h"

namespace fp {
namespace {

cv::Scalar Bgr(const std::array<std::uint8_t, 3>& rgb) {
  return {double(rgb[2]), double(rgb[1]), double(rgb[0])};
}

cv::Scalar TypeColour(PlaceType t) {
  return Bgr(PlaceTypeRgb(t));
}

const cv::Scalar kEdgeColour(160, 160, 160);
const cv::Scalar kTrajectoryColour(190, 190, 190);
// Near-black: no place type has it, and the text (pure black) is not taken for it in tests.
const cv::Scalar kLoopClosureColour = Bgr(kLoopClosureRgb);
const cv::Scalar kWallColour(215, 205, 195);  // the floor plan under the truth: light, bluish

// Map panels: a square chart of equal scale on both axes, with room for the tick labels.
constexpr int kPanel = 600;
constexpr int kChartLeft = 60, kChartTop = 40, kChartSize = 500;
constexpr int kLegendHeight = 40;

std::string Encode(const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw Error("cannot encode PNG");
  return std::string(buf.begin(), buf.end());
}

// The chart of panel `k` (0 left, 1 right) around `pts`: equal metres per pixel on both axes,
// a metre of margin.
Chart FitChart(cv::Mat& img, int k, const std::vector<cv::Point2d>& pts) {
  double min_x = 0, max_x = 1, min_y = 0, max_y = 1;
  if (!pts.empty()) {
    min_x = min_y = std::numeric_limits<double>::infinity();
    max_x = max_y = -min_x;
    for (const auto& p : pts) {
      min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
  }
  const double span = std::max({max_x - min_x, max_y - min_y, 1.0}) + 2.0;
  const double cx = 0.5 * (min_x + max_x), cy = 0.5 * (min_y + max_y);
  return Chart(img, cv::Rect(k * kPanel + kChartLeft, kChartTop, kChartSize, kChartSize),
               cx - span / 2, cx + span / 2, cy - span / 2, cy + span / 2);
}

// The floor plan's walls (its dark pixels) under `chart`: plan pixel (col, row) is the square
// of side `resolution` metres whose corner is at (col, rows − 1 − row) · resolution (the
// simulator's frame: origin at the image's bottom-left corner, y up).
void DrawFloorPlan(cv::Mat& img, const Chart& chart, const FloorPlanUnderlay& plan) {
  const cv::Rect& area = chart.area();
  // Plan pixel centre → chart pixel, as an affine map (x and y scale, y flipped).
  const cv::Point2d a = chart.Project(0.0, 0.0), b = chart.Project(1.0, 1.0);
  const double sx = (b.x - a.x) * plan.resolution, sy = (b.y - a.y) * plan.resolution;
  const double rows = plan.image.rows;
  cv::Mat m = (cv::Mat_<double>(2, 3) << sx, 0, a.x - area.x + 0.5 * sx, 0, -sy,
               a.y - area.y + (rows - 0.5) * sy);
  cv::Mat grey;
  if (plan.image.channels() == 1) {
    grey = plan.image;
  } else {
    cv::cvtColor(plan.image, grey, cv::COLOR_BGR2GRAY);
  }
  cv::Mat warped;
  cv::warpAffine(grey, warped, m, area.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 255);
  cv::Mat roi = img(area);
  roi.setTo(kWallColour, warped < 128);
}

// Where a panel draws node `id`, if anywhere.
using NodePosition = std::function<std::optional<cv::Point>(int id)>;

bool IsNode(const TopoMap& map, int id) {
  return id >= 0 && static_cast<std::size_t>(id) < map.size();
}

// The closing edge thick and black, where the map has it, and a black ring at the node.
void DrawLoopClosures(cv::Mat& img, const TopoMap& map, const std::vector<LoopClosure>& closures,
                      const NodePosition& at) {
  for (const LoopClosure& c : closures) {
    if (!IsNode(map, c.to)) continue;
    const auto to = at(c.to);
    if (!to) continue;
    if (IsNode(map, c.from) && map.FindEdge(c.from, c.to)) {
      if (const auto from = at(c.from)) {
        cv::line(img, *from, *to, kLoopClosureColour, 2, cv::LINE_AA);
      }
    }
    cv::circle(img, *to, 8, kLoopClosureColour, 2, cv::LINE_AA);
  }
}

void DrawEdges(cv::Mat& img, const TopoMap& map, const NodePosition& at) {
  for (const MapEdge& e : map.edges()) {
    const auto a = at(e.from), b = at(e.to);
    if (a && b) cv::line(img, *a, *b, kEdgeColour, 1, cv::LINE_AA);
  }
}

// Each node as a dot coloured by its place type.
void DrawNodes(cv::Mat& img, const TopoMap& map, const NodePosition& at) {
  for (const MapNode& n : map.nodes()) {
    const auto p = at(n.id);
    if (p) cv::circle(img, *p, 4, TypeColour(n.place.type), cv::FILLED, cv::LINE_AA);
  }
}

void DrawMapLegend(cv::Mat& img, bool truth, bool plan) {
  std::vector<LegendEntry> entries;
  const std::pair<PlaceType, const char*> types[] = {
      {PlaceType::kCorridor, "corridor"}, {PlaceType::kLIntersection, "L"},
      {PlaceType::kTIntersection, "T"},   {PlaceType::kCrossIntersection, "+"},
      {PlaceType::kRoom, "room"},         {PlaceType::kUnknown, "unknown"}};
  for (const auto& [type, name] : types) {
    entries.push_back({name, TypeColour(type), LegendEntry::Mark::kDot});
  }
  entries.push_back({"edge", kEdgeColour, LegendEntry::Mark::kLine});
  entries.push_back({"loop closure", kLoopClosureColour, LegendEntry::Mark::kRing});
  if (truth) entries.push_back({"true trajectory", kTrajectoryColour, LegendEntry::Mark::kLine});
  if (plan) entries.push_back({"floor plan", kWallColour, LegendEntry::Mark::kLine});
  DrawLegend(img, {10, img.rows - 14}, entries);
}

}  // namespace

std::string RenderMapPng(const TopoMap& map, const std::vector<EventOutcome>& trace,
                         const std::optional<FloorPlanUnderlay>& plan) {
  const bool truth = std::any_of(trace.begin(), trace.end(),
                                 [](const EventOutcome& o) { return o.truth.has_value(); });
  cv::Mat img(kPanel + kLegendHeight, truth ? 2 * kPanel : kPanel, CV_8UC3,
              cv::Scalar(255, 255, 255));
  const std::vector<LoopClosure> closures = LoopClosures(trace);
  std::vector<cv::Point2d> odo;
  for (const MapNode& n : map.nodes()) odo.emplace_back(n.pose.x, n.pose.y);
  const Chart left = FitChart(img, 0, odo);
  const NodePosition at_odometry = [&](int id) -> std::optional<cv::Point> {
    const Pose2D& p = map.node(id).pose;
    return left.At(p.x, p.y);
  };
  left.DrawAxes("x (m)", "y (m)");
  DrawEdges(img, map, at_odometry);
  DrawLoopClosures(img, map, closures, at_odometry);
  DrawNodes(img, map, at_odometry);
  cv::putText(img, "map (odometry frame, re-anchored)", {kChartLeft, 20}, cv::FONT_HERSHEY_SIMPLEX,
              0.5, {0, 0, 0}, 1, cv::LINE_8);
  if (truth) {
    std::vector<cv::Point2d> tp;
    for (const auto& o : trace) {
      if (o.truth) tp.emplace_back(o.truth->pose.x, o.truth->pose.y);
    }
    const Chart right = FitChart(img, 1, tp);
    if (plan) DrawFloorPlan(img, right, *plan);
    right.DrawAxes("x (m)", "y (m)");
    right.Polyline(tp, kTrajectoryColour);
    const NodePosition at_truth = [&](int id) -> std::optional<cv::Point> {
      const auto p = NodeTruthPosition(map.node(id));
      if (!p) return std::nullopt;
      return right.At(p->x, p->y);
    };
    DrawLoopClosures(img, map, closures, at_truth);
    DrawNodes(img, map, at_truth);
    cv::putText(img, "truth: trajectory, nodes at their places' mean", {kPanel + kChartLeft, 20},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_8);
  }
  DrawMapLegend(img, truth, plan.has_value());
  return Encode(img);
}

std::string RenderEntropyPng(const std::vector<EventOutcome>& trace, double alpha) {
  // Two charts over the events: the entropy with α above, the best node's belief below; the
  // events that made a node and those that closed a loop marked on both.
  const int w = 960, h = 520, left = 70, right = 30;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double max_h = alpha;
  for (const auto& o : trace) max_h = std::max(max_h, o.entropy);
  max_h = std::max(max_h * 1.1, 1e-3);
  const double last = std::max<double>(static_cast<double>(trace.size()) - 1.0, 1.0);
  const Chart top(img, cv::Rect(left, 40, w - left - right, 190), 0.0, last, 0.0, max_h);
  const Chart bottom(img, cv::Rect(left, 290, w - left - right, 150), 0.0, last, 0.0, 1.0);
  const cv::Scalar entropy_colour(200, 0, 0), alpha_colour(0, 0, 200), belief_colour(0, 150, 0);
  const cv::Scalar new_node_colour(0, 140, 255);
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double x = static_cast<double>(i);
    if (trace[i].loop_closure) {
      for (const Chart* c : {&top, &bottom}) {
        cv::line(img, c->At(x, 0.0), c->At(x, c == &top ? max_h : 1.0), kLoopClosureColour, 1);
      }
    }
    if (trace[i].new_node) {
      const cv::Point p = top.At(x, 0.0);
      cv::circle(img, {p.x, p.y - 4}, 3, new_node_colour, cv::FILLED, cv::LINE_AA);
    }
  }
  std::vector<cv::Point2d> entropy, belief;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    entropy.emplace_back(static_cast<double>(i), trace[i].entropy);
    belief.emplace_back(static_cast<double>(i), trace[i].best_belief);
  }
  top.DrawAxes("place event", "H(b) (nats)");
  bottom.DrawAxes("place event", "belief of the best node");
  top.Polyline(entropy, entropy_colour);
  char label[64];
  std::snprintf(label, sizeof(label), "alpha = %.2f", alpha);
  top.HorizontalLine(alpha, alpha_colour, label);
  bottom.Polyline(belief, belief_colour);
  DrawLegend(img, {left, h - 14},
             {{"entropy H(b)", entropy_colour, LegendEntry::Mark::kLine},
              {"alpha (sure below)", alpha_colour, LegendEntry::Mark::kLine},
              {"best node's belief", belief_colour, LegendEntry::Mark::kLine},
              {"new node", new_node_colour, LegendEntry::Mark::kDot},
              {"loop closure", kLoopClosureColour, LegendEntry::Mark::kLine}});
  return Encode(img);
}

}  // namespace fp
