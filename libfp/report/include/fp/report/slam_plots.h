// The pictures of a topo-slam run: map.png (the map beside the true trajectory) and entropy.png
// (the belief's entropy and the best node's probability over the events), as PNG bytes.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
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

/// Where map.png drew what, for a test to look there: the panels' charts, the legend's entries
/// (only what the picture shows) and its area, the node ids drawn and where.
struct MapPictureInfo {
  cv::Rect map_panel, truth_panel;  ///< the charts (truth_panel empty without a truth)
  std::vector<std::string> legend;  ///< the legend's labels, in order
  cv::Rect legend_area;             ///< the rows the legend takes (inside the picture)
  /// The node ids drawn as text, with their boxes (a label that would overlap one already drawn
  /// is left out, so that a large map stays readable).
  std::vector<std::pair<int, cv::Rect>> node_labels;
  /// The rigid fit of the map onto the truth (rotation and shift, no scale) that puts the map
  /// panel in the truth's frame, and its root-mean-square error over the nodes (m).
  bool fitted_to_truth = false;
  double fit_rms_m = 0.0;
};

/// map.png, titled with `run_name` and the map's size. With a truth: left, the map — nodes,
/// edges and loop closures, coloured by place type, with their ids — in the truth's frame (the
/// best rigid fit of the nodes' map poses onto their true positions) over the true trajectory;
/// right, the true trajectory with each node at its places' mean true position, over `plan`
/// when given; both at one scale over one area, so that they compare by eye. Without one: the
/// map at its map poses. Loop closures in black (closing edge, ring at the node); axes in
/// metres; a legend of what is drawn, wrapped onto as many rows as it needs. PNG bytes.
std::string RenderMapPng(const TopoMap& map, const std::vector<EventOutcome>& trace,
                         const std::optional<FloorPlanUnderlay>& plan = std::nullopt,
                         const std::string& run_name = "", MapPictureInfo* info = nullptr);

/// Where entropy.png drew what: its charts, the strips of marks and the legend.
struct EntropyPictureInfo {
  cv::Rect entropy_chart, belief_chart;
  cv::Rect new_node_strip, loop_closure_strip;  ///< a tick per event that made a node / closed
  std::vector<std::string> legend;
  cv::Rect legend_area;
};

/// entropy.png: above, H(b) over the events with α; under it a strip with a tick per event that
/// made a new node and one with a black triangle per loop closure (marks that stay apart on a
/// run of thousands of events); below, the best node's belief; axes with ticks, a legend.
std::string RenderEntropyPng(const std::vector<EventOutcome>& trace, double entropy_threshold,
                             const std::string& run_name = "", EntropyPictureInfo* info = nullptr);

}  // namespace fp
