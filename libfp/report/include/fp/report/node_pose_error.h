// How far the map's node poses are from the truth: the RMS distance between each node's pose
// and where the robot truly stood when it made the node (the first of MapNode::truth_poses: a
// node's pose is the robot's pose at its making), after the best rigid alignment of the two
// (rotation and translation, no scale: Umeyama's least-squares solution, Kabsch's in the plane),
// since a map's frame is the first odometry's, not the truth's. Measured on the final poses and
// on the poses the nodes were made at (TopoSlam::poses_as_made): what the relaxation of the map
// (slam/map_relaxation.h) changed.
#pragma once

#include <optional>
#include <vector>

#include "fp/common/pose.h"
#include "fp/slam/topo_map.h"

namespace fp {

/// The RMS distance (metres) between `estimated[i]` and `truth[i]` over the i with a truth, after
/// the rigid transform that makes it least; nothing with fewer than two such pairs.
std::optional<double> RigidRmsError(const std::vector<Pose2D>& estimated,
                                    const std::vector<std::optional<Pose2D>>& truth);

struct NodePoseError {
  int nodes = 0;               ///< nodes with a true position
  double rms_as_made_m = 0.0;  ///< the poses the nodes were made at
  double rms_final_m = 0.0;    ///< the map's final poses (relaxed, when it was)
};

/// The error of `map`'s node poses and of `as_made` (one per node); nothing when fewer than two
/// nodes have a true position.
std::optional<NodePoseError> EvaluateNodePoses(const TopoMap& map,
                                               const std::vector<Pose2D>& as_made);

}  // namespace fp
