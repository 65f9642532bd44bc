#include "fp/test/refound_rate.h"

#include <mrpt/poses/CPose2D.h>

#include <cmath>

namespace fp::test {

RefoundFigure RefoundRate(const std::vector<std::vector<Feature>>& laser,
                          const std::vector<std::optional<Pose2D>>& poses, char symbol,
                          bool front_only, double max_move, double max_turn_deg) {
  constexpr double kDeg = M_PI / 180.0;
  RefoundFigure out;
  std::size_t refound = 0;
  for (std::size_t k = 0; k + 1 < laser.size() && k + 1 < poses.size(); ++k) {
    if (!poses[k] || !poses[k + 1]) continue;
    const auto& a = *poses[k];
    const auto& b = *poses[k + 1];
    const mrpt::poses::CPose2D delta =
        mrpt::poses::CPose2D(b.x, b.y, b.phi) - mrpt::poses::CPose2D(a.x, a.y, a.phi);
    if (std::hypot(delta.x(), delta.y()) > max_move ||
        std::abs(delta.phi()) > max_turn_deg * kDeg) {
      continue;
    }
    ++out.pairs;
    for (const auto& c : laser[k]) {
      if (c.symbol != symbol) continue;
      const double x = c.value * std::cos(c.bearing), y = c.value * std::sin(c.bearing);
      double lx = 0, ly = 0;
      delta.inverseComposePoint(x, y, lx, ly);
      if (front_only && lx < 0.2) continue;
      const double predicted = WrapBearing(std::atan2(ly, lx));
      ++out.features;
      for (const auto& d : laser[k + 1]) {
        if (d.symbol == symbol && AngularDistance(d.bearing, predicted) < 3.0 * kDeg) {
          ++refound;
          break;
        }
      }
    }
  }
  out.rate = out.features ? static_cast<double>(refound) / out.features : 0.0;
  return out;
}

}  // namespace fp::test
