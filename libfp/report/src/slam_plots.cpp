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
#include "fp/common/text_format.h"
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
const cv::Scalar kWallColour(150, 140, 130);  // the floor plan under the truth: a bluish grey
const cv::Scalar kIdColour(70, 70, 70);       // node ids: dark, not the text's black
const cv::Scalar kWhite(255, 255, 255);

// Map panels: a square chart of equal scale on both axes, with room for the tick labels above
// (the panel's caption) and below (ticks, axis name).
constexpr int kPanel = 700;
constexpr int kChartLeft = 72, kChartTop = 86, kChartSize = 600;
constexpr int kBelowChart = 52;
constexpr int kNodeRadius = 5;
constexpr double kIdScale = 0.42;

std::string Encode(const cv::Mat& img) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw Error("cannot encode PNG");
  return std::string(buf.begin(), buf.end());
}

std::string FileName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A chart around `pts` at `origin` (its top left corner): equal metres per pixel on both axes, a
// metre of margin.
Chart FitChart(cv::Mat& img, cv::Point origin, const std::vector<cv::Point2d>& pts) {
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
  return Chart(img, cv::Rect(origin.x, origin.y, kChartSize, kChartSize), cx - span / 2,
               cx + span / 2, cy - span / 2, cy + span / 2);
}

// A rotation and a shift of the plane.
struct Rigid {
  double angle = 0.0, tx = 0.0, ty = 0.0;
  cv::Point2d operator()(const cv::Point2d& p) const {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * p.x - s * p.y + tx, s * p.x + c * p.y + ty};
  }
};

// The rigid motion that best maps each `from` onto its `to` (least squares; Kabsch in the plane),
// with its root-mean-square error; the identity without pairs.
Rigid FitRigid(const std::vector<cv::Point2d>& from, const std::vector<cv::Point2d>& to,
               double* rms) {
  Rigid r;
  *rms = 0.0;
  const std::size_t n = from.size();
  if (n == 0) return r;
  cv::Point2d a(0, 0), b(0, 0);
  for (std::size_t i = 0; i < n; ++i) a += from[i], b += to[i];
  a /= static_cast<double>(n);
  b /= static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d p = from[i] - a, q = to[i] - b;
    sxx += p.x * q.x + p.y * q.y;
    sxy += p.x * q.y - p.y * q.x;
  }
  r.angle = n > 1 ? std::atan2(sxy, sxx) : 0.0;
  const double c = std::cos(r.angle), s = std::sin(r.angle);
  r.tx = b.x - (c * a.x - s * a.y);
  r.ty = b.y - (s * a.x + c * a.y);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d d = r(from[i]) - to[i];
    sum += d.dot(d);
  }
  *rms = std::sqrt(sum / static_cast<double>(n));
  return r;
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
    cv::circle(img, *to, kNodeRadius + 4, kLoopClosureColour, 2, cv::LINE_AA);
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
    if (p) cv::circle(img, *p, kNodeRadius, TypeColour(n.place.type), cv::FILLED, cv::LINE_AA);
  }
}

// Each node's id beside it, inside `area`, unless it would overlap a node or an id drawn
// already (a large map would be a blur of digits); returns the ids drawn with their boxes.
std::vector<std::pair<int, cv::Rect>> DrawNodeIds(cv::Mat& img, const TopoMap& map,
                                                  const NodePosition& at, const cv::Rect& area) {
  std::vector<cv::Rect> taken;
  for (const MapNode& n : map.nodes()) {
    if (const auto p = at(n.id)) {
      taken.emplace_back(p->x - kNodeRadius, p->y - kNodeRadius, 2 * kNodeRadius + 1,
                         2 * kNodeRadius + 1);
    }
  }
  std::vector<std::pair<int, cv::Rect>> drawn;
  for (const MapNode& n : map.nodes()) {
    const auto p = at(n.id);
    if (!p) continue;
    const std::string text = std::to_string(n.id);
    int base = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kIdScale, 1, &base);
    const cv::Rect box(p->x + kNodeRadius + 2, p->y - kNodeRadius - size.height - 1, size.width + 2,
                       size.height + 3);
    if ((box & area) != box) continue;
    const bool overlaps = std::any_of(taken.begin(), taken.end(),
                                      [&](const cv::Rect& r) { return (r & box).area() > 0; });
    if (overlaps) continue;
    DrawText(img, text, {box.x + 1, box.y + size.height + 1}, kIdColour, kIdScale);
    taken.push_back(box);
    drawn.emplace_back(n.id, box);
  }
  return drawn;
}

// The legend's entries: the place types the map's nodes have, then the marks drawn.
std::vector<LegendEntry> MapLegend(const TopoMap& map, bool loop_closures, bool truth, bool plan) {
  std::vector<LegendEntry> entries;
  const std::pair<PlaceType, const char*> types[] = {
      {PlaceType::kCorridor, "corridor"}, {PlaceType::kLIntersection, "L"},
      {PlaceType::kTIntersection, "T"},   {PlaceType::kCrossIntersection, "+"},
      {PlaceType::kRoom, "room"},         {PlaceType::kUnknown, "type unknown"}};
  for (const auto& [type, name] : types) {
    // A copy: C++17 lambdas cannot capture a structured binding.
    const PlaceType t = type;
    const bool drawn = std::any_of(map.nodes().begin(), map.nodes().end(),
                                   [t](const MapNode& n) { return n.place.type == t; });
    if (drawn) entries.push_back({name, TypeColour(type), LegendEntry::Mark::kDot});
  }
  if (!map.edges().empty()) entries.push_back({"edge", kEdgeColour, LegendEntry::Mark::kLine});
  if (loop_closures) {
    entries.push_back({"loop closure", kLoopClosureColour, LegendEntry::Mark::kRing});
  }
  if (truth) entries.push_back({"true trajectory", kTrajectoryColour, LegendEntry::Mark::kLine});
  if (plan) entries.push_back({"floor plan walls", kWallColour, LegendEntry::Mark::kBox});
  return entries;
}

}  // namespace

std::string RenderMapPng(const TopoMap& map, const std::vector<EventOutcome>& trace,
                         const std::optional<FloorPlanUnderlay>& plan, const std::string& run_name,
                         MapPictureInfo* info) {
  const bool truth = std::any_of(trace.begin(), trace.end(),
                                 [](const EventOutcome& o) { return o.truth.has_value(); });
  const std::vector<LoopClosure> closures = LoopClosures(trace);
  bool closure_drawn = false;
  for (const LoopClosure& c : closures) closure_drawn |= IsNode(map, c.to);
  const std::vector<LegendEntry> legend = MapLegend(map, closure_drawn, truth, plan.has_value());
  const int width = truth ? 2 * kPanel : kPanel;
  const int legend_top = kChartTop + kChartSize + kBelowChart;
  const int legend_rows = LegendRows(legend, width - 20);
  cv::Mat img(legend_top + legend_rows * kTextRow + 12, width, CV_8UC3, kWhite);
  MapPictureInfo out;

  // Where each node is drawn: its map pose; with a truth, that moved by the rigid fit of the
  // nodes' map poses onto their true positions, so that both panels are in the truth's frame.
  Rigid fit;
  std::vector<cv::Point2d> true_path, node_truth, fitted;
  if (truth) {
    std::vector<cv::Point2d> from, to;
    for (const MapNode& n : map.nodes()) {
      if (const auto t = NodeTruthPosition(n)) {
        from.emplace_back(n.pose.x, n.pose.y);
        to.emplace_back(t->x, t->y);
      }
    }
    fit = FitRigid(from, to, &out.fit_rms_m);
    out.fitted_to_truth = !from.empty();
    for (const auto& o : trace) {
      if (o.truth) true_path.emplace_back(o.truth->pose.x, o.truth->pose.y);
    }
    node_truth = to;
  }
  const auto map_point = [&](int id) {
    const Pose2D& p = map.node(id).pose;
    return fit({p.x, p.y});
  };
  for (const MapNode& n : map.nodes()) fitted.push_back(map_point(n.id));
  // One area for both panels: every point either draws.
  std::vector<cv::Point2d> all = fitted;
  all.insert(all.end(), true_path.begin(), true_path.end());
  all.insert(all.end(), node_truth.begin(), node_truth.end());

  const std::string title =
      Printf("%s%s%zu nodes, %zu edges, %zu loop closures",
             run_name.empty() ? "" : FileName(run_name).c_str(), run_name.empty() ? "" : ": ",
             map.size(), map.edges().size(), closures.size());
  DrawTitle(img, title, {12, 28});

  const Chart left = FitChart(img, {kChartLeft, kChartTop}, all);
  const NodePosition at_map = [&](int id) -> std::optional<cv::Point> {
    const cv::Point2d p = map_point(id);
    return left.At(p.x, p.y);
  };
  left.DrawAxes("x (m)", "y (m)");
  if (truth) left.Polyline(true_path, kTrajectoryColour);
  DrawEdges(img, map, at_map);
  DrawLoopClosures(img, map, closures, at_map);
  DrawNodes(img, map, at_map);
  out.node_labels = DrawNodeIds(img, map, at_map, left.area());
  out.map_panel = left.area();
  char caption[160];
  if (out.fitted_to_truth) {
    std::snprintf(caption, sizeof(caption),
                  "map in the truth's frame (rigid fit of its poses, rms %.2f m)", out.fit_rms_m);
  } else {
    std::snprintf(caption, sizeof(caption), "map (poses: the odometry, re-anchored)");
  }
  DrawText(img, caption, {kChartLeft, kChartTop - 34});
  if (truth) {
    const Chart right = FitChart(img, {kPanel + kChartLeft, kChartTop}, all);
    if (plan) DrawFloorPlan(img, right, *plan);
    right.DrawAxes("x (m)", "y (m)");
    right.Polyline(true_path, kTrajectoryColour);
    const NodePosition at_truth = [&](int id) -> std::optional<cv::Point> {
      const auto p = NodeTruthPosition(map.node(id));
      if (!p) return std::nullopt;
      return right.At(p->x, p->y);
    };
    DrawLoopClosures(img, map, closures, at_truth);
    DrawNodes(img, map, at_truth);
    DrawNodeIds(img, map, at_truth, right.area());
    out.truth_panel = right.area();
    DrawText(img, "truth: the trajectory, each node at its places' mean",
             {kPanel + kChartLeft, kChartTop - 34});
  }
  out.legend_area = cv::Rect(10, legend_top, width - 20, legend_rows * kTextRow);
  DrawLegend(img, out.legend_area, legend);
  for (const LegendEntry& e : legend) out.legend.push_back(e.label);
  if (info) *info = out;
  return Encode(img);
}

std::string RenderEntropyPng(const std::vector<EventOutcome>& trace, double alpha,
                             const std::string& run_name, EntropyPictureInfo* info) {
  // Two charts over the events: the entropy with α above, the best node's belief below; between
  // them a strip of the events that made a node and one of those that closed a loop.
  const int w = 1100, left = 130, right = 30;
  const int strip = 16;
  const cv::Rect entropy_area(left, 66, w - left - right, 200);
  const cv::Rect new_node_strip(left, 320, w - left - right, strip);
  const cv::Rect closure_strip(left, 344, w - left - right, strip);
  const cv::Rect belief_area(left, 396, w - left - right, 150);
  const cv::Scalar entropy_colour(200, 0, 0), alpha_colour(0, 0, 200), belief_colour(0, 150, 0);
  const cv::Scalar new_node_colour(0, 140, 255);
  std::vector<LegendEntry> legend{{"entropy H(b)", entropy_colour, LegendEntry::Mark::kLine},
                                  {"alpha = " + TickLabel(alpha, 0.01) + " (sure below)",
                                   alpha_colour, LegendEntry::Mark::kLine},
                                  {"best node's belief", belief_colour, LegendEntry::Mark::kLine}};
  const bool any_new =
      std::any_of(trace.begin(), trace.end(), [](const EventOutcome& o) { return o.new_node; });
  const bool any_closure =
      std::any_of(trace.begin(), trace.end(), [](const EventOutcome& o) { return o.loop_closure; });
  if (any_new) legend.push_back({"new node", new_node_colour, LegendEntry::Mark::kBox});
  if (any_closure) legend.push_back({"loop closure", kLoopClosureColour, LegendEntry::Mark::kBox});
  const int legend_top = belief_area.y + belief_area.height + kBelowChart;
  const int legend_rows = LegendRows(legend, w - left);
  cv::Mat img(legend_top + legend_rows * kTextRow + 12, w, CV_8UC3, kWhite);

  double max_h = alpha;
  for (const auto& o : trace) max_h = std::max(max_h, o.entropy);
  max_h = std::max(max_h * 1.1, 1e-3);
  const double last = std::max<double>(static_cast<double>(trace.size()) - 1.0, 1.0);
  const Chart top(img, entropy_area, 0.0, last, 0.0, max_h);
  const Chart marks(img, new_node_strip, 0.0, last, 0.0, 1.0);
  const Chart bottom(img, belief_area, 0.0, last, 0.0, 1.0);
  DrawTitle(img,
            (run_name.empty() ? std::string() : FileName(run_name) + ": ") +
                std::to_string(trace.size()) + " place events",
            {12, 28});

  // The strips: a tick per new node, a triangle per loop closure, each in its own row.
  cv::rectangle(img, new_node_strip, {235, 235, 235}, cv::FILLED);
  cv::rectangle(img, closure_strip, {235, 235, 235}, cv::FILLED);
  DrawText(img, "new node", {10, new_node_strip.y + 13});
  DrawText(img, "loop closure", {10, closure_strip.y + 13});
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const int x = marks.At(static_cast<double>(i), 0.0).x;
    if (trace[i].new_node) {
      cv::line(img, {x, new_node_strip.y + 1}, {x, new_node_strip.y + strip - 2}, new_node_colour,
               1);
    }
    if (trace[i].loop_closure) {
      const std::vector<cv::Point> triangle{{x, closure_strip.y + 2},
                                            {x - 5, closure_strip.y + strip - 2},
                                            {x + 5, closure_strip.y + strip - 2}};
      cv::fillConvexPoly(img, triangle, kLoopClosureColour, cv::LINE_AA);
    }
  }
  std::vector<cv::Point2d> entropy, belief;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    entropy.emplace_back(static_cast<double>(i), trace[i].entropy);
    belief.emplace_back(static_cast<double>(i), trace[i].best_belief);
  }
  top.DrawAxes("place event", "H(b) (nats)");
  bottom.DrawAxes("place event", "belief of the best node");
  // α across the chart, named in the legend: a label on the line would lie on the curve.
  cv::line(img, top.At(0.0, alpha), top.At(last, alpha), alpha_colour, 1, cv::LINE_8);
  top.Polyline(entropy, entropy_colour);
  bottom.Polyline(belief, belief_colour);
  const cv::Rect legend_area(left, legend_top, w - left, legend_rows * kTextRow);
  DrawLegend(img, legend_area, legend);
  if (info) {
    info->entropy_chart = entropy_area;
    info->belief_chart = belief_area;
    info->new_node_strip = new_node_strip;
    info->loop_closure_strip = closure_strip;
    info->legend.clear();
    for (const LegendEntry& e : legend) info->legend.push_back(e.label);
    info->legend_area = legend_area;
  }
  return Encode(img);
}

}  // namespace fp
