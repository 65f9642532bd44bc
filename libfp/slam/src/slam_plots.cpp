// The two pictures of slam_report.h, drawn with OpenCV.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "fp/common/error.h"
#include "fp/slam/map_drawing.h"
#include "fp/slam/slam_report.h"

namespace fp {
namespace {

cv::Scalar Bgr(const std::array<std::uint8_t, 3>& rgb) {
  return {double(rgb[2]), double(rgb[1]), double(rgb[0])};
}

cv::Scalar TypeColour(PlaceType t) {
  return Bgr(PlaceTypeRgb(t));
}

// Maps world coordinates into a square panel with a margin, y up.
struct Frame {
  double min_x = 0, min_y = 0, scale = 1;
  int x0 = 0, size = 500;
  cv::Point operator()(double x, double y) const {
    return {x0 + 30 + static_cast<int>((x - min_x) * scale),
            size - 30 - static_cast<int>((y - min_y) * scale)};
  }
};

Frame FitFrame(const std::vector<cv::Point2d>& pts, int x0, int size) {
  Frame f;
  f.x0 = x0;
  f.size = size;
  if (pts.empty()) return f;
  double max_x = -std::numeric_limits<double>::infinity(), max_y = max_x;
  f.min_x = f.min_y = std::numeric_limits<double>::infinity();
  for (const auto& p : pts) {
    f.min_x = std::min(f.min_x, p.x), f.min_y = std::min(f.min_y, p.y);
    max_x = std::max(max_x, p.x), max_y = std::max(max_y, p.y);
  }
  const double span = std::max({max_x - f.min_x, max_y - f.min_y, 1.0});
  f.scale = (size - 60) / span;
  return f;
}

std::string Encode(const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw Error("cannot encode PNG");
  return std::string(buf.begin(), buf.end());
}

const cv::Scalar kEdgeColour(160, 160, 160);
// Near-black: no place type has it, and the text (pure black) is not taken for it in tests.
const cv::Scalar kLoopClosureColour = Bgr(kLoopClosureRgb);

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

void DrawTrajectory(cv::Mat& img, const std::vector<cv::Point2d>& path, const Frame& g) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    cv::line(img, g(path[i - 1].x, path[i - 1].y), g(path[i].x, path[i].y),
             cv::Scalar(190, 190, 190), 1, cv::LINE_AA);
  }
}

void DrawLegend(cv::Mat& img, int y) {
  const std::pair<PlaceType, const char*> legend[] = {
      {PlaceType::kCorridor, "corridor"}, {PlaceType::kLIntersection, "L"},
      {PlaceType::kTIntersection, "T"},   {PlaceType::kCrossIntersection, "+"},
      {PlaceType::kRoom, "room"},         {PlaceType::kUnknown, "unknown"}};
  int x = 10;
  for (const auto& [type, name] : legend) {
    cv::circle(img, {x + 5, y}, 5, TypeColour(type), cv::FILLED);
    cv::putText(img, name, {x + 14, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0});
    x += 100;
  }
}

}  // namespace

std::string RenderMapPng(const TopoMap& map, const std::vector<EventOutcome>& trace) {
  const int panel = 600;
  const bool truth = std::any_of(trace.begin(), trace.end(),
                                 [](const EventOutcome& o) { return o.truth.has_value(); });
  cv::Mat img(panel + 40, truth ? 2 * panel : panel, CV_8UC3, cv::Scalar(255, 255, 255));
  const std::vector<LoopClosure> closures = LoopClosures(trace);
  std::vector<cv::Point2d> odo;
  for (const MapNode& n : map.nodes()) odo.emplace_back(n.pose.x, n.pose.y);
  const Frame f = FitFrame(odo, 0, panel);
  const NodePosition at_odometry = [&](int id) -> std::optional<cv::Point> {
    const Pose2D& p = map.node(id).pose;
    return f(p.x, p.y);
  };
  DrawEdges(img, map, at_odometry);
  DrawLoopClosures(img, map, closures, at_odometry);
  DrawNodes(img, map, at_odometry);
  cv::putText(img, "map (odometry frame); black: loop closures", {10, 20}, cv::FONT_HERSHEY_SIMPLEX,
              0.5, {0, 0, 0});
  if (truth) {
    std::vector<cv::Point2d> tp;
    for (const auto& o : trace) {
      if (o.truth) tp.emplace_back(o.truth->pose.x, o.truth->pose.y);
    }
    const Frame g = FitFrame(tp, panel, panel);
    DrawTrajectory(img, tp, g);
    const NodePosition at_truth = [&](int id) -> std::optional<cv::Point> {
      const auto p = NodeTruthPosition(map.node(id));
      if (!p) return std::nullopt;
      return g(p->x, p->y);
    };
    DrawLoopClosures(img, map, closures, at_truth);
    DrawNodes(img, map, at_truth);
    cv::putText(img, "truth: trajectory, nodes at their places' mean", {panel + 10, 20},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0});
  }
  DrawLegend(img, panel + 20);
  return Encode(img);
}

std::string RenderEntropyPng(const std::vector<EventOutcome>& trace, double alpha) {
  const int w = 900, h = 360, left = 50, right = 20, top = 30, bottom = 40;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double max_h = alpha;
  for (const auto& o : trace) max_h = std::max(max_h, o.entropy);
  max_h = std::max(max_h * 1.1, 1e-3);
  const int n = std::max<int>(static_cast<int>(trace.size()) - 1, 1);
  const auto px = [&](int i) { return left + (w - left - right) * i / n; };
  const auto py = [&](double v, double top_value) {
    return h - bottom - static_cast<int>((h - top - bottom) * v / top_value);
  };
  cv::rectangle(img, {left, top}, {w - right, h - bottom}, {0, 0, 0});
  cv::line(img, {left, py(alpha, max_h)}, {w - right, py(alpha, max_h)}, {0, 0, 200}, 1);
  for (std::size_t i = 1; i < trace.size(); ++i) {
    const int a = static_cast<int>(i) - 1, b = static_cast<int>(i);
    cv::line(img, {px(a), py(trace[i - 1].entropy, max_h)}, {px(b), py(trace[i].entropy, max_h)},
             {200, 0, 0}, 1, cv::LINE_AA);
    cv::line(img, {px(a), py(trace[i - 1].best_belief, 1.0)},
             {px(b), py(trace[i].best_belief, 1.0)}, {0, 150, 0}, 1, cv::LINE_AA);
  }
  char label[128];
  std::snprintf(label, sizeof(label),
                "blue: entropy H(b) [0, %.2f nats]   red: alpha = %.2f   "
                "green: belief of the best node [0, 1]",
                max_h, alpha);
  cv::putText(img, label, {left, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0});
  std::snprintf(label, sizeof(label), "place events 0..%zu", trace.empty() ? 0 : trace.size() - 1);
  cv::putText(img, label, {left, h - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0});
  return Encode(img);
}

}  // namespace fp
