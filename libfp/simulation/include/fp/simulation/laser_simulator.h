// The two 180° laser range finders of the paper's robot (Tapus et al. 2004, §2: front and back,
// together 360°), simulated against a FloorplanWorld. Each scan is an MRPT
// CObservation2DRangeScan (aperture π, rightToLeft, ray i at −π/2 + i·π/(rays−1) in the sensor
// frame) whose intensity channel is high on the world's reflectors, so that the beacon extractor
// (docs/design.md "Features and fingerprints") has something to find. Ranges: exact grid ray
// casting plus Gaussian noise; dropouts and rays beyond max_range are invalid.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/simulation/floorplan_world.h"

namespace mrpt::obs {
class CObservation2DRangeScan;
}

namespace fp {

/// The most rays a simulated 180° scan may have (0.018° apart; real scanners have a few hundred
/// to ~1100): each frame holds two scans, and two billion rays would take 12 GB.
inline constexpr int kMaxRays = 10000;

/// Laser parameters; INI section [simulated_laser] (fp-extract's [laser] is another thing).
struct SimulatedLaserOptions : public TableOptions<SimulatedLaserOptions> {
  static constexpr const char* kSection = "simulated_laser";
  int rays = 361;                    ///< rays: rays per 180° scan, in [2, kMaxRays]
  double max_range = 30.0;           ///< max_range: m; farther rays are invalid
  double range_noise = 0.01;         ///< range_noise: std. dev. of the range (m)
  double dropout_probability = 0.0;  ///< dropout_probability: chance a ray returns nothing
  int intensity_wall = 40;           ///< intensity_wall: intensity of an ordinary surface
  int intensity_reflector = 250;     ///< intensity_reflector: intensity on a reflector
  double intensity_noise = 5.0;      ///< intensity_noise: std. dev. of the intensity
  double front_x = 0.0;              ///< front_x: front laser's x on the robot (m), facing front
  double rear_x = 0.0;               ///< rear_x: rear laser's x on the robot (m), facing back

  /// Throws fp::Error naming the first invalid key.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<SimulatedLaserOptions>& Table();
};

/// A scan of the laser mounted at `sensor` (robot frame) on a robot at `robot` (map frame),
/// labelled `label`, with noise drawn from `rng`; people occlude. The scan's sensorPose is
/// `sensor`; its timestamp is left for the caller.
std::shared_ptr<mrpt::obs::CObservation2DRangeScan> SimulateScan(
    const FloorplanWorld& world, const Pose2D& robot, const Pose2D& sensor,
    const std::string& label, const SimulatedLaserOptions& options,
    const std::vector<Person>& people, std::mt19937& rng);

}  // namespace fp
