#include "fp/report/map_scene.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/opengl/CAxis.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CSphere.h>
#include <mrpt/opengl/CText.h>
#include <mrpt/serialization/CArchive.h>
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/common/gzip_bytes.h"
#include "fp/report/map_drawing.h"
#include "fp/report/node_truth.h"

namespace fp {
namespace {

using mrpt::opengl::CSetOfLines;
using mrpt::opengl::CSetOfObjects;

constexpr float kNodeRadius = 0.2f;  // metres: a place is a metre or two wide
constexpr float kMargin = 1.0f;      // metres around the drawn points

struct Box {
  float min_x = std::numeric_limits<float>::infinity(), min_y = min_x;
  float max_x = -std::numeric_limits<float>::infinity(), max_y = max_x;
  void Add(double x, double y) {
    min_x = std::min(min_x, static_cast<float>(x)), max_x = std::max(max_x, static_cast<float>(x));
    min_y = std::min(min_y, static_cast<float>(y)), max_y = std::max(max_y, static_cast<float>(y));
  }
  bool empty() const { return !(min_x <= max_x); }
};

CSetOfLines::Ptr Lines(const char* name, const std::array<std::uint8_t, 3>& rgb, float width) {
  auto lines = CSetOfLines::Create();
  lines->setName(name);
  lines->setColor_u8(rgb[0], rgb[1], rgb[2]);
  lines->setLineWidth(width);
  return lines;
}

// One panel: nodes where `at` puts them, the edges between them, the loop closures, and axes
// over the box of everything drawn; `extra` (the truth's trajectory) is inside the box too.
CSetOfObjects::Ptr Panel(const char* name, const char* label, const TopoMap& map,
                         const std::vector<LoopClosure>& closures,
                         const std::function<std::optional<Pose2D>(const MapNode&)>& at,
                         const std::vector<Pose2D>& extra, Box& box) {
  auto panel = CSetOfObjects::Create();
  panel->setName(name);
  std::vector<std::optional<Pose2D>> where(map.size());
  for (const MapNode& n : map.nodes()) {
    where[static_cast<std::size_t>(n.id)] = at(n);
    const auto& p = where[static_cast<std::size_t>(n.id)];
    if (!p) continue;
    box.Add(p->x, p->y);
    auto sphere = mrpt::opengl::CSphere::Create(kNodeRadius);
    sphere->setName("node " + std::to_string(n.id));
    const auto rgb = PlaceTypeRgb(n.place.type);
    sphere->setColor_u8(rgb[0], rgb[1], rgb[2]);
    sphere->setLocation(p->x, p->y, kNodeRadius);
    panel->insert(sphere);
  }
  for (const Pose2D& p : extra) box.Add(p.x, p.y);
  auto edges = Lines("edges", {160, 160, 160}, 1.5f);
  for (const MapEdge& e : map.edges()) {
    const auto& a = where[static_cast<std::size_t>(e.from)];
    const auto& b = where[static_cast<std::size_t>(e.to)];
    if (a && b) edges->appendLine(a->x, a->y, 0.05, b->x, b->y, 0.05);
  }
  panel->insert(edges);
  auto loops = Lines("loop closures", kLoopClosureRgb, 4.0f);
  for (const LoopClosure& c : closures) {
    if (c.from < 0 || !map.FindEdge(c.from, c.to)) continue;
    const auto& a = where[static_cast<std::size_t>(c.from)];
    const auto& b = where[static_cast<std::size_t>(c.to)];
    if (a && b) loops->appendLine(a->x, a->y, 0.1, b->x, b->y, 0.1);
  }
  panel->insert(loops);
  if (!box.empty()) {
    auto axes = mrpt::opengl::CAxis::Create(box.min_x - kMargin, box.min_y - kMargin, 0.0f,
                                            box.max_x + kMargin, box.max_y + kMargin, 1.0f,
                                            /*frecuency=*/1.0f, /*lineWidth=*/1.0f,
                                            /*marks=*/true);
    axes->setName("axes");
    panel->insert(axes);
    auto text = mrpt::opengl::CText::Create(label);
    text->setName("label");
    text->setLocation(box.min_x, box.max_y + kMargin + 0.5f, 0.0);
    panel->insert(text);
  }
  return panel;
}

}  // namespace

std::string MapSceneFile(const TopoMap& map, const std::vector<EventOutcome>& trace) {
  const std::vector<LoopClosure> closures = LoopClosures(trace);
  mrpt::opengl::COpenGLScene scene;
  Box map_box;
  scene.insert(Panel(
      "map", "map (odometry frame)", map, closures,
      [](const MapNode& n) -> std::optional<Pose2D> { return n.pose; }, {}, map_box));
  std::vector<Pose2D> trajectory;
  for (const EventOutcome& o : trace) {
    if (o.truth) trajectory.push_back(o.truth->pose);
  }
  if (!trajectory.empty()) {
    Box truth_box;
    auto truth = Panel(
        "truth", "truth", map, closures, [](const MapNode& n) { return NodeTruthPosition(n); },
        trajectory, truth_box);
    auto path_lines = Lines("trajectory", {190, 190, 190}, 1.0f);
    for (std::size_t i = 1; i < trajectory.size(); ++i) {
      path_lines->appendLine(trajectory[i - 1].x, trajectory[i - 1].y, 0.0, trajectory[i].x,
                             trajectory[i].y, 0.0);
    }
    truth->insert(path_lines);
    // Beside the map, its left edge a few metres past the map's right edge.
    const float shift = map_box.empty() ? 0.0f : map_box.max_x - truth_box.min_x + 4.0f * kMargin;
    truth->setLocation(shift, map_box.empty() ? 0.0f : map_box.min_y - truth_box.min_y, 0.0);
    scene.insert(truth);
  }
  // Serialised in memory and compressed here (gzip_bytes.h: saveToFile does not report a failed
  // write); level 1, CFileGZOutputStream's default that saveToFile uses.
  mrpt::io::CMemoryStream serialised;
  mrpt::serialization::archiveFrom(serialised) << scene;
  return GzipBytes(std::string(static_cast<const char*>(serialised.getRawBufferData()),
                               serialised.getTotalBytesCount()),
                   1);
}

void WriteMapScene(const std::string& path, const TopoMap& map,
                   const std::vector<EventOutcome>& trace) {
  WriteFileAtomically(path, MapSceneFile(map, trace));
}

}  // namespace fp
