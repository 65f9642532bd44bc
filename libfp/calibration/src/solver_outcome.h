// How a Ceres solve ended, in the tools' own words. Ceres' Summary::message and BriefReport()
// are its internals ("User callback returned SOLVER_TERMINATE_SUCCESSFULLY.", "Ceres Solver
// Report: ..."): what fp-calibrate prints is said from the termination type instead.
#pragma once

#include <ceres/ceres.h>

#include <string>

namespace fp {

inline std::string SolverOutcome(const ceres::GradientProblemSolver::Summary& summary) {
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
      return "converged";
    case ceres::NO_CONVERGENCE:
      return "the iteration budget spent";
    case ceres::USER_SUCCESS:
      return "stopped when the held-out data got no better";
    default:
      return "stopped without a better step";
  }
}

}  // namespace fp
