#include "fp/slam/map_relaxation.h"

#include <cmath>

#include "fp/common/error.h"

namespace fp {

const OptionTable<MapRelaxationOptions>& MapRelaxationOptions::Table() {
  using O = MapRelaxationOptions;
  static const OptionTable<O> table{{
      BoolKey("relax", &O::relax),
      RealKey("odometry_xy_floor", &O::odometry_xy_floor, Above(0)),
      RealKey("odometry_xy_per_metre", &O::odometry_xy_per_metre, AtLeast(0)),
      RealKey("odometry_phi_floor", &O::odometry_phi_floor, Above(0)),
      RealKey("odometry_phi_per_metre", &O::odometry_phi_per_metre, AtLeast(0)),
      RealKey("odometry_phi_per_radian", &O::odometry_phi_per_radian, AtLeast(0)),
      RealKey("scan_sigma_xy", &O::scan_sigma_xy, Above(0)),
      RealKey("scan_sigma_phi", &O::scan_sigma_phi, Above(0)),
      RealKey("place_sigma", &O::place_sigma, Above(0)),
      IntegerKey("max_iterations", &O::max_iterations, AtLeast(1)),
  }};
  return table;
}

void MapRelaxationOptions::Validate() const {
  Table().Validate(*this);
}

int MapRelaxation::AddEvent(const Pose2D& odometry, const Pose2D& map_pose) {
  const int v = graph_.AddVertex(map_pose);
  if (v == 0) graph_.Fix(0);  // the map's frame is the first event's
  if (last_odometry_) {
    const Pose2D drive = RelativePose(*last_odometry_, odometry);
    const double d = std::hypot(drive.x, drive.y);
    PoseGraphEdge e;
    e.from = v - 1;
    e.to = v;
    e.between = drive;
    e.sigma_xy = options_.odometry_xy_floor + options_.odometry_xy_per_metre * d;
    e.sigma_phi = options_.odometry_phi_floor + options_.odometry_phi_per_metre * d +
                  options_.odometry_phi_per_radian * std::abs(drive.phi);
    graph_.AddEdge(e);
  }
  last_odometry_ = odometry;
  return v;
}

void MapRelaxation::NodeMadeAtLastEvent(int node) {
  if (graph_.size() == 0 || node != static_cast<int>(node_vertex_.size())) {
    throw Error("map relaxation: node " + std::to_string(node) + " made out of order");
  }
  node_vertex_.push_back(static_cast<int>(graph_.size()) - 1);
}

void MapRelaxation::LastEventAtNode(int node, const std::optional<ScanAlignment>& at_node) {
  if (node < 0 || node >= static_cast<int>(node_vertex_.size()) || graph_.size() == 0) return;
  const int v = static_cast<int>(graph_.size()) - 1;
  const int w = node_vertex_[static_cast<std::size_t>(node)];
  if (v == w) return;
  PoseGraphEdge e;
  e.from = w;
  e.to = v;
  e.robust = true;
  if (at_node) {
    e.between = at_node->pose;
    e.sigma_xy = options_.scan_sigma_xy;
    e.sigma_phi = options_.scan_sigma_phi;
  } else {
    // Somewhere within the place, heading unknown.
    e.sigma_xy = options_.place_sigma;
    e.sigma_phi = 10.0;
  }
  graph_.AddEdge(e);
}

std::optional<Pose2D> MapRelaxation::Relax(TopoMap& map) {
  if (!options_.relax || graph_.size() < 2) return std::nullopt;
  graph_.Relax(options_.max_iterations);
  ++relaxations_;
  for (std::size_t n = 0; n < node_vertex_.size() && n < map.size(); ++n) {
    map.node(static_cast<int>(n)).pose = graph_.pose(node_vertex_[n]);
  }
  return graph_.pose(static_cast<int>(graph_.size()) - 1);
}

}  // namespace fp
