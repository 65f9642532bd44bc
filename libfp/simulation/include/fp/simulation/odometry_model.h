// Odometry for simulated and replayed runs: pose increments between consecutive true poses,
// corrupted with a seeded Gaussian noise model whose standard deviations grow with the distance
// and the turn (the linear Gaussian model of MRPT's CActionRobotMovement2D, so the stored
// covariance matches the noise actually added). The POMDP's actions (docs/design.md "Localization
// and mapping") come from these increments.
#pragma once

#include <memory>
#include <random>
#include <string>

#include "fp/common/option_table.h"
#include "fp/simulation/floorplan_world.h"

namespace mrpt::obs {
class CActionCollection;
}

namespace fp {

/// Odometry noise: sd_xy = a1·d + a2·|dphi| + min_std_xy, sd_phi = a3·d + a4·|dphi| + min_std_phi
/// (d in m, angles in rad); INI section [odometry].
struct OdometryNoiseOptions : public TableOptions<OdometryNoiseOptions> {
  static constexpr const char* kSection = "odometry";
  double a1 = 0.05;            ///< a1: m of xy noise per m travelled
  double a2 = 0.01;            ///< a2: m of xy noise per rad turned
  double a3 = 0.02;            ///< a3: rad of heading noise per m travelled
  double a4 = 0.05;            ///< a4: rad of heading noise per rad turned
  double min_std_xy = 0.005;   ///< min_std_xy: m
  double min_std_phi = 0.003;  ///< min_std_phi: rad

  /// Throws fp::Error naming the first invalid key.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<OdometryNoiseOptions>& Table();
};

/// The increment `to` ⊖ `from`, expressed in the frame of `from` (phi wrapped to (−π, π]).
Pose2D PoseIncrement(const Pose2D& from, const Pose2D& to);

/// `increment` plus noise drawn from `rng` with the model's standard deviations.
Pose2D NoisyIncrement(const Pose2D& increment, const OdometryNoiseOptions& options,
                      std::mt19937& rng);

/// An action collection holding one CActionRobotMovement2D for the odometry reading
/// `increment` (its covariance from the model), stamped `timestamp` (s, UNIX epoch).
std::shared_ptr<mrpt::obs::CActionCollection> MakeOdometryAction(
    const Pose2D& increment, const OdometryNoiseOptions& options, double timestamp);

}  // namespace fp
