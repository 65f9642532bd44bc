// What topo-slam writes for people and scripts: the per-event trace (CSV), the report (JSON and
// text) and the two pictures (map.png, entropy.png). Schemas in README "topo-slam".
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fp/slam/slam_evaluation.h"
#include "fp/slam/topo_map.h"
#include "fp/slam/topo_slam.h"

namespace fp {

/// Seconds spent per stage, in the order the stages ran.
using StageTimings = std::vector<std::pair<std::string, double>>;

struct SlamRunSummary {
  std::string input;
  int events = 0;
  int loop_closures = 0;
  int map_writes = 0;
  int frames = 0;              ///< sensory frames read
  int frames_with_scans = 0;   ///< of them, with a 2D laser scan
  int frames_with_images = 0;  ///< with a camera image
  std::optional<SlamEvaluation> evaluation;
  double accuracy_radius = 2.0;
  StageTimings timings;
};

/// trace.csv: a header line, then one line per event (README "trace.csv").
std::string FormatTraceCsv(const std::vector<EventOutcome>& trace);

/// report.json.
std::string FormatSlamReportJson(const TopoMap& map, const SlamRunSummary& summary);

/// report.txt (the same for people).
std::string FormatSlamReportText(const TopoMap& map, const SlamRunSummary& summary);

/// A floor plan to draw under the truth panel of map.png: its dark pixels are walls; pixel
/// (col, row) covers [col, col + 1) × [rows − 1 − row, rows − row) · `resolution` metres (the
/// frame of fp-simulate's worlds: origin at the bottom-left corner, y up).
struct FloorPlanUnderlay {
  cv::Mat image;             ///< 8-bit grey or BGR
  double resolution = 0.05;  ///< metres per pixel
};

/// map.png: left, the nodes at their odometry poses with the edges, coloured by place type;
/// right (when the trace has truth), the true trajectory with each node at its mean true
/// position, over `plan` when given; in both, the trace's loop closures in black (closing edge,
/// ring at the node), axes in metres (equal scale), a legend. PNG bytes.
std::string RenderMapPng(const TopoMap& map, const std::vector<EventOutcome>& trace,
                         const std::optional<FloorPlanUnderlay>& plan = std::nullopt);

/// entropy.png: above, H(b) over the events with α; below, the best node's belief; events that
/// made a new node and loop closures marked; axes with ticks, a legend. PNG bytes.
std::string RenderEntropyPng(const std::vector<EventOutcome>& trace, double entropy_threshold);

}  // namespace fp
