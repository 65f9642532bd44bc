#include "fp/report/node_pose_error.h"

#include <cmath>

namespace fp {

std::optional<double> RigidRmsError(const std::vector<Pose2D>& estimated,
                                    const std::vector<std::optional<Pose2D>>& truth) {
  // Centroids, then the rotation that maximises Σ q · R p (closed form in the plane).
  double px = 0, py = 0, qx = 0, qy = 0;
  int n = 0;
  for (std::size_t i = 0; i < estimated.size() && i < truth.size(); ++i) {
    if (!truth[i]) continue;
    px += estimated[i].x, py += estimated[i].y, qx += truth[i]->x, qy += truth[i]->y;
    ++n;
  }
  if (n < 2) return std::nullopt;
  px /= n, py /= n, qx /= n, qy /= n;
  double sxx = 0, sxy = 0;  // Σ a·b and Σ a×b of the centred pairs
  for (std::size_t i = 0; i < estimated.size() && i < truth.size(); ++i) {
    if (!truth[i]) continue;
    const double ax = estimated[i].x - px, ay = estimated[i].y - py;
    const double bx = truth[i]->x - qx, by = truth[i]->y - qy;
    sxx += ax * bx + ay * by;
    sxy += ax * by - ay * bx;
  }
  const double theta = std::atan2(sxy, sxx);
  const double c = std::cos(theta), s = std::sin(theta);
  double sum = 0;
  for (std::size_t i = 0; i < estimated.size() && i < truth.size(); ++i) {
    if (!truth[i]) continue;
    const double ax = estimated[i].x - px, ay = estimated[i].y - py;
    const double dx = c * ax - s * ay - (truth[i]->x - qx);
    const double dy = s * ax + c * ay - (truth[i]->y - qy);
    sum += dx * dx + dy * dy;
  }
  return std::sqrt(sum / n);
}

std::optional<NodePoseError> EvaluateNodePoses(const TopoMap& map,
                                               const std::vector<Pose2D>& as_made) {
  std::vector<Pose2D> final_poses;
  std::vector<std::optional<Pose2D>> truth;
  for (const MapNode& node : map.nodes()) {
    final_poses.push_back(node.pose);
    truth.push_back(node.truth_poses.empty() ? std::nullopt
                                             : std::optional<Pose2D>(node.truth_poses.front()));
  }
  const std::optional<double> after = RigidRmsError(final_poses, truth);
  const std::optional<double> before = RigidRmsError(as_made, truth);
  if (!after || !before) return std::nullopt;
  NodePoseError e;
  for (const auto& t : truth) e.nodes += t ? 1 : 0;
  e.rms_as_made_m = *before;
  e.rms_final_m = *after;
  return e;
}

}  // namespace fp
