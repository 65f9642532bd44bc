// What topo-slam writes for scripts and people about a run: the per-event trace (CSV) and the
// report (JSON and text). Schemas in apps/topo-slam/README.md; the pictures are slam_plots.h.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fp/report/node_pose_error.h"
#include "fp/report/slam_evaluation.h"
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
  int frames = 0;                ///< sensory frames read
  int frames_with_scans = 0;     ///< of them, with a 2D laser scan
  int frames_with_images = 0;    ///< with a camera image
  long long ranges_dropped = 0;  ///< laser ranges made invalid as read (not finite, too far)
  std::optional<SlamEvaluation> evaluation;
  /// The nodes' pose error against the truth (node_pose_error.h), with a truth.
  std::optional<NodePoseError> node_pose_error;
  int relaxations = 0;  ///< of the map, when loops closed (slam/map_relaxation.h)
  double accuracy_radius = 2.0;
  StageTimings timings;
};

/// trace.csv: a header line, then one line per event (docs/outputs.md, trace.csv).
std::string FormatTraceCsv(const std::vector<EventOutcome>& trace);

/// report.json.
std::string FormatSlamReportJson(const TopoMap& map, const SlamRunSummary& summary);

/// report.txt (the same for people).
std::string FormatSlamReportText(const TopoMap& map, const SlamRunSummary& summary);

}  // namespace fp
