// The pictures of a topo-slam run: map.png (the map beside the true trajectory) and entropy.png
// (the belief's entropy and the best node's probability over the events), as PNG bytes.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fp/slam/topo_map.h"
#include "fp/slam/topo_slam.h"

namespace fp {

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
