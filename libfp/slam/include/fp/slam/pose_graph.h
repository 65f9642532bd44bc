// A planar pose graph relaxed by least squares: vertices are robot poses, edges say where one
// vertex lies in the frame of another, with a standard deviation per axis. Relax() moves every
// vertex but the fixed ones to the poses that fit all edges best (Levenberg–Marquardt, Ceres,
// sparse Cholesky): the residual of an edge a → b with measurement z is
//   (R(φ_a)ᵀ (t_b − t_a) − z_t) / σ_t   and   wrap(φ_b − φ_a − z_φ) / σ_φ.
// Edges may be robust (a Cauchy loss of scale 1 in these standardised units): an edge that
// disagrees with the others by many σ, such as a wrong loop closure, then pulls little instead
// of bending the whole graph. The SLAM loop (topo_slam.h) relaxes its node poses with it when a
// loop closes: MRPT's own graph-SLAM module needs MRPT's GUI library, which the core does not
// link, while Ceres is already the project's solver.
#pragma once

#include <cstddef>
#include <vector>

#include "fp/common/pose.h"

namespace fp {

struct PoseGraphEdge {
  int from = -1;
  int to = -1;
  Pose2D between;          ///< the pose of `to` in the frame of `from`
  double sigma_xy = 1.0;   ///< metres, > 0
  double sigma_phi = 1.0;  ///< radians, > 0
  bool robust = false;
};

/// What a relaxation did.
struct PoseGraphRelaxation {
  bool converged = false;
  int iterations = 0;
  double cost_before = 0.0;  ///< ½ Σ of the squared standardised residuals (robust edges' loss)
  double cost_after = 0.0;
};

class PoseGraph {
 public:
  /// A vertex at `pose` (its initial guess); returns its id (0, 1, ...).
  int AddVertex(const Pose2D& pose);
  /// Throws fp::Error for unknown ids, equal ids or sigmas that are not finite and > 0.
  void AddEdge(const PoseGraphEdge& edge);
  /// Vertex `v` keeps its pose (at least one vertex is fixed: the graph's gauge).
  void Fix(int v);

  std::size_t size() const { return poses_.size(); }
  std::size_t edges() const { return edges_.size(); }
  const Pose2D& pose(int v) const { return poses_.at(static_cast<std::size_t>(v)); }
  /// Sets vertex `v`'s current pose (a new guess, e.g. where the robot is now believed to be).
  void SetPose(int v, const Pose2D& pose);

  /// Relaxes the vertices that are not fixed, from their current poses, for at most
  /// `max_iterations`. Without any fixed vertex, vertex 0 is held.
  PoseGraphRelaxation Relax(int max_iterations = 50);

 private:
  std::vector<Pose2D> poses_;
  std::vector<char> fixed_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace fp
