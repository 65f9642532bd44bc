// topo-slam on a rawlog: frames → place events → fingerprints and place descriptions → the
// SLAM loop (topo_slam.h). The library side of the topo-slam tool, so that tests can drive it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fp/pipeline/config.h"
#include "fp/report/slam_report.h"
#include "fp/slam/topo_map.h"
#include "fp/slam/topo_slam.h"

namespace fp {

struct TopoSlamInputs {
  std::string rawlog;
  std::string truth;  ///< empty: no ground truth
  TopoMap initial;    ///< empty: mapping from scratch
  bool mapping = true;
  double accuracy_radius = 2.0;
};

struct TopoSlamRunResult {
  TopoMap map;
  std::vector<EventOutcome> trace;
  SlamRunSummary summary;
  /// What was found wrong with the rawlog and undone or worked round (rawlog_io.h), one line
  /// each, for the tool to print as warnings.
  std::vector<std::string> warnings;
};

/// Throws fp::Error for a config topo-slam cannot run with: the camera's lower band or band
/// layers ([camera] lower_band, band_layers; a map's nodes hold one ring). RunTopoSlam checks
/// it first too.
void CheckTopoSlamConfig(const Config& config);

/// Runs the whole job. `progress` (may be empty) gets the fraction of the rawlog read and the
/// number of events so far. Throws fp::Error naming the file on bad input (missing or corrupt
/// rawlog, a truth file with fewer lines than the rawlog has frames).
TopoSlamRunResult RunTopoSlam(const Config& config, const TopoSlamInputs& inputs,
                              const std::function<void(double, int)>& progress = {});

}  // namespace fp
