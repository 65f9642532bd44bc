#include "fp/common/pose.h"

#include <cmath>

namespace fp {

Pose2D RelativePose(const Pose2D& a, const Pose2D& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double c = std::cos(a.phi);
  const double s = std::sin(a.phi);
  double dphi = std::remainder(b.phi - a.phi, 2.0 * M_PI);
  return {c * dx + s * dy, -s * dx + c * dy, dphi};
}

Pose2D ComposePose(const Pose2D& a, const Pose2D& step) {
  const double c = std::cos(a.phi);
  const double s = std::sin(a.phi);
  return {a.x + c * step.x - s * step.y, a.y + s * step.x + c * step.y,
          std::remainder(a.phi + step.phi, 2.0 * M_PI)};
}

}  // namespace fp
