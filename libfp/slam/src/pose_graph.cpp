#include "fp/slam/pose_graph.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "fp/common/error.h"

namespace fp {
namespace {

// The standardised residual of one edge, for Ceres' automatic derivatives.
struct EdgeResidual {
  EdgeResidual(const Pose2D& z, double sigma_xy, double sigma_phi)
      : z_(z), inv_xy_(1.0 / sigma_xy), inv_phi_(1.0 / sigma_phi) {}

  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T c = cos(a[2]), s = sin(a[2]);
    r[0] = (c * dx + s * dy - z_.x) * inv_xy_;
    r[1] = (-s * dx + c * dy - z_.y) * inv_xy_;
    const T d = b[2] - a[2] - z_.phi;
    r[2] = atan2(sin(d), cos(d)) * inv_phi_;  // wrapped into (−π, π]
    return true;
  }

  Pose2D z_;
  double inv_xy_, inv_phi_;
};

}  // namespace

int PoseGraph::AddVertex(const Pose2D& pose) {
  poses_.push_back(pose);
  fixed_.push_back(0);
  return static_cast<int>(poses_.size()) - 1;
}

void PoseGraph::AddEdge(const PoseGraphEdge& e) {
  const auto n = static_cast<int>(poses_.size());
  if (e.from < 0 || e.from >= n || e.to < 0 || e.to >= n || e.from == e.to) {
    throw Error("pose graph: an edge " + std::to_string(e.from) + " -> " + std::to_string(e.to) +
                " between vertices that are not two of its " + std::to_string(n));
  }
  if (!(e.sigma_xy > 0.0 && std::isfinite(e.sigma_xy) && e.sigma_phi > 0.0 &&
        std::isfinite(e.sigma_phi))) {
    throw Error("pose graph: an edge's standard deviations must be finite and > 0");
  }
  edges_.push_back(e);
}

void PoseGraph::Fix(int v) {
  fixed_.at(static_cast<std::size_t>(v)) = 1;
}

void PoseGraph::SetPose(int v, const Pose2D& pose) {
  poses_.at(static_cast<std::size_t>(v)) = pose;
}

PoseGraphRelaxation PoseGraph::Relax(int max_iterations) {
  PoseGraphRelaxation out;
  if (poses_.size() < 2 || edges_.empty()) {
    out.converged = true;
    return out;
  }
  std::vector<std::array<double, 3>> x(poses_.size());
  for (std::size_t v = 0; v < poses_.size(); ++v) x[v] = {poses_[v].x, poses_[v].y, poses_[v].phi};
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  for (const PoseGraphEdge& e : edges_) {
    auto* cost = new ceres::AutoDiffCostFunction<EdgeResidual, 3, 3, 3>(
        new EdgeResidual(e.between, e.sigma_xy, e.sigma_phi));
    ceres::LossFunction* loss = e.robust ? new ceres::CauchyLoss(1.0) : nullptr;
    problem.AddResidualBlock(cost, loss, x[static_cast<std::size_t>(e.from)].data(),
                             x[static_cast<std::size_t>(e.to)].data());
  }
  bool any_fixed = false;
  for (std::size_t v = 0; v < poses_.size(); ++v) {
    if (!fixed_[v] || !problem.HasParameterBlock(x[v].data())) continue;
    problem.SetParameterBlockConstant(x[v].data());
    any_fixed = true;
  }
  if (!any_fixed && problem.HasParameterBlock(x[0].data())) {
    problem.SetParameterBlockConstant(x[0].data());
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = max_iterations;
  so.num_threads = 1;  // the same relaxed poses on every machine
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.cost_before = summary.initial_cost;
  out.cost_after = summary.final_cost;
  if (summary.termination_type == ceres::FAILURE) return out;  // poses kept as they were
  for (std::size_t v = 0; v < poses_.size(); ++v) {
    poses_[v] = {x[v][0], x[v][1], std::remainder(x[v][2], 2.0 * M_PI)};
  }
  return out;
}

}  // namespace fp
