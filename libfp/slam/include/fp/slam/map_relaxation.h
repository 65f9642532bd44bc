// The relaxation of the map's node poses (INI section [relaxation]). A topological map's nodes
// are placed where the odometry put the robot when it made them, and the odometry drifts: after
// a loop closes, the drift stays in the poses, so the motion model's near moves and the
// re-anchoring (odometry_frame.h) would predict later revisits from the wrong place. The SLAM
// loop therefore keeps a pose graph (pose_graph.h) over the place events of its session:
//   - one vertex per event, at the robot's pose in the map's frame, joined to the previous
//     event's by the odometry driven between them (σ from the drive, as the odometry's noise);
//   - a node is the vertex of the event that made it (its pose is that vertex's);
//   - an event at a known node (sure of it, or whose scan fits the node's almost exactly) is
//     joined to the node's vertex: by the scan alignment when the scans were checked, else only
//     "within a place" (σ = place_sigma, heading free). These edges are robust, so one wrong
//     merge does not bend the whole map;
// and relaxes it when a loop closes. The nodes then take their vertices' relaxed poses, and the
// odometry's frame is re-anchored where the relaxed graph puts the robot. Only a map begun in
// this session is relaxed (a loaded map's poses are another session's: it stays as it is).
#pragma once

#include <optional>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/matching/scan_alignment.h"
#include "fp/slam/pose_graph.h"
#include "fp/slam/topo_map.h"

namespace fp {

/// INI section [relaxation].
struct MapRelaxationOptions : public TableOptions<MapRelaxationOptions> {
  static constexpr const char* kSection = "relaxation";
  /// false: the node poses stay where they were made.
  bool relax = true;
  /// The odometry edge's σ between two events d metres and Δφ apart: σ_xy = odometry_xy_floor
  /// + odometry_xy_per_metre·d, σ_φ = odometry_phi_floor + odometry_phi_per_metre·d +
  /// odometry_phi_per_radian·|Δφ|, as a wheel odometry's noise grows.
  double odometry_xy_floor = 0.02;        ///< metres
  double odometry_xy_per_metre = 0.05;    ///< metres per metre
  double odometry_phi_floor = 0.01;       ///< radians
  double odometry_phi_per_metre = 0.02;   ///< radians per metre
  double odometry_phi_per_radian = 0.05;  ///< radians per radian turned
  /// An event whose scan was aligned with a node's: σ of where the alignment puts the robot.
  double scan_sigma_xy = 0.1;    ///< metres
  double scan_sigma_phi = 0.03;  ///< radians
  /// An event at a node without a scan alignment: within a place of the node (metres).
  double place_sigma = 1.0;
  int max_iterations = 50;

  void Validate() const;
  static const OptionTable<MapRelaxationOptions>& Table();
};

class MapRelaxation {
 public:
  explicit MapRelaxation(const MapRelaxationOptions& options) : options_(options) {}

  /// The next event: at `map_pose` in the map's frame (the current guess), with odometry reading
  /// `odometry`. Returns its vertex.
  int AddEvent(const Pose2D& odometry, const Pose2D& map_pose);
  /// Node `node` (the next id) was made at the last event.
  void NodeMadeAtLastEvent(int node);
  /// The last event is at node `node` (of this session; others are ignored): where `at_node`
  /// puts the robot in the node's frame, when the scans were aligned.
  void LastEventAtNode(int node, const std::optional<ScanAlignment>& at_node);

  /// Relaxes the graph; every node of this session takes its vertex's pose. Returns the last
  /// event's relaxed pose, or nothing when nothing was relaxed.
  std::optional<Pose2D> Relax(TopoMap& map);

  int relaxations() const { return relaxations_; }
  std::size_t vertices() const { return graph_.size(); }

 private:
  MapRelaxationOptions options_;
  PoseGraph graph_;
  std::vector<int> node_vertex_;  ///< per node of this session, its vertex
  std::optional<Pose2D> last_odometry_;
  int relaxations_ = 0;
};

}  // namespace fp
