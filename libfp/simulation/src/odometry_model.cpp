// Odometry increments and their noise (see the header).
#include "fp/simulation/odometry_model.h"

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/poses/CPose2D.h>

#include <cmath>

#include "fp/common/error.h"

namespace fp {

const OptionTable<OdometryNoiseOptions>& OdometryNoiseOptions::Table() {
  using O = OdometryNoiseOptions;
  static const OptionTable<O> table{{
      RealKey("a1", &O::a1, AtLeast(0)),
      RealKey("a2", &O::a2, AtLeast(0)),
      RealKey("a3", &O::a3, AtLeast(0)),
      RealKey("a4", &O::a4, AtLeast(0)),
      RealKey("min_std_xy", &O::min_std_xy, AtLeast(0)),
      RealKey("min_std_phi", &O::min_std_phi, AtLeast(0)),
  }};
  return table;
}

void OdometryNoiseOptions::Validate() const {
  Table().Validate(*this);
}

namespace {
double WrapPi(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}
}  // namespace

Pose2D PoseIncrement(const Pose2D& from, const Pose2D& to) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double c = std::cos(from.phi), s = std::sin(from.phi);
  return {c * dx + s * dy, -s * dx + c * dy, WrapPi(to.phi - from.phi)};
}

Pose2D NoisyIncrement(const Pose2D& inc, const OdometryNoiseOptions& o, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double d = std::hypot(inc.x, inc.y), turn = std::fabs(inc.phi);
  const double sd_xy = o.a1 * d + o.a2 * turn + o.min_std_xy;
  const double sd_phi = o.a3 * d + o.a4 * turn + o.min_std_phi;
  const double nx = normal(rng), ny = normal(rng), np = normal(rng);
  return {inc.x + sd_xy * nx, inc.y + sd_xy * ny, WrapPi(inc.phi + sd_phi * np)};
}

std::shared_ptr<mrpt::obs::CActionCollection> MakeOdometryAction(const Pose2D& inc,
                                                                 const OdometryNoiseOptions& o,
                                                                 double timestamp) {
  mrpt::obs::CActionRobotMovement2D move;
  mrpt::obs::CActionRobotMovement2D::TMotionModelOptions model;
  model.modelSelection = mrpt::obs::CActionRobotMovement2D::mmGaussian;
  model.gaussianModel.a1 = o.a1;
  model.gaussianModel.a2 = o.a2;
  model.gaussianModel.a3 = o.a3;
  model.gaussianModel.a4 = o.a4;
  model.gaussianModel.minStdXY = o.min_std_xy;
  model.gaussianModel.minStdPHI = o.min_std_phi;
  move.computeFromOdometry(mrpt::poses::CPose2D(inc.x, inc.y, inc.phi), model);
  move.timestamp = mrpt::Clock::fromDouble(timestamp);
  auto actions = std::make_shared<mrpt::obs::CActionCollection>();
  actions->insert(move);
  return actions;
}

}  // namespace fp
