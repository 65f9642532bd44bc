// The simulated robot's sensor rig and the tool's whole configuration: the two 180° lasers
// (front facing forward, rear facing backward) and the panoramic camera of the paper's robot
// (Tapus et al. 2004, §2), and how one sensory frame is made from a pose. The INI file has one
// section per part: [world] [simulated_laser] [simulated_camera] [omni] [places] [path] [odometry]
// [carmen].
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/sensors/converted_log_faults.h"
#include "fp/simulation/floorplan_world.h"
#include "fp/simulation/laser_simulator.h"
#include "fp/simulation/odometry_model.h"
#include "fp/simulation/omni_camera.h"
#include "fp/simulation/panorama_renderer.h"
#include "fp/simulation/place_sampler.h"
#include "fp/simulation/tour_planner.h"

namespace mrpt::obs {
class CSensoryFrame;
}

namespace fp {

/// CARMEN replay parameters; INI section [carmen].
struct CarmenOptions : public TableOptions<CarmenOptions> {
  static constexpr const char* kSection = "carmen";
  /// max_range: readings >= this (or <= 0) are invalid (m)
  double max_range = kCarmenMaxRangeM;

  /// Throws fp::Error naming the first invalid key.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<CarmenOptions>& Table();
};

/// Every section of the fp-simulate INI file.
struct SimulatorConfig {
  WorldOptions world;
  SimulatedLaserOptions laser;
  CameraOptions camera;
  OmniOptions omni;
  PlaceOptions places;
  TourOptions path;
  OdometryNoiseOptions odometry;
  CarmenOptions carmen;

  /// visit(options) for each section's options struct, in file order (ini_schema.h).
  template <class Self, class Visit>
  static void VisitSections(Self& c, Visit&& visit) {
    visit(c.world);
    visit(c.laser);
    visit(c.camera);
    visit(c.omni);
    visit(c.places);
    visit(c.path);
    visit(c.odometry);
    visit(c.carmen);
  }
};

/// Defaults overridden by the INI at `path` (empty: defaults). Throws fp::Error "PATH: reason"
/// naming the key of an invalid value, or for a missing file.
SimulatorConfig LoadSimulatorConfig(const std::string& path);
/// The configuration as INI text (every key).
std::string FormatSimulatorConfig(const SimulatorConfig& config);

/// Sensor labels, as the rest of the project expects them.
inline constexpr const char* kLaserFrontLabel = "LASER_FRONT";
inline constexpr const char* kLaserRearLabel = "LASER_REAR";
inline constexpr const char* kCameraPanoLabel = "CAMERA_PANO";
inline constexpr const char* kCameraOmniLabel = "CAMERA_OMNI";

/// One sensory frame at `robot`: LASER_FRONT, LASER_REAR, CAMERA_PANO (and CAMERA_OMNI if
/// [omni] enabled, made from the same panorama), all stamped
/// `timestamp` (s, UNIX epoch), noise from `rng`, `people` occluding.
std::shared_ptr<mrpt::obs::CSensoryFrame> SenseAt(const FloorplanWorld& world, const Pose2D& robot,
                                                  const SimulatorConfig& config,
                                                  const std::vector<Person>& people,
                                                  double timestamp, std::mt19937& rng);

}  // namespace fp
