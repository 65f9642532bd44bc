// The sensor rig and the simulator's configuration (see the header).
#include "fp/simulation/sensor_rig.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/core/Clock.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <cmath>

#include "fp/common/error.h"
#include "fp/common/ini_schema.h"
#include "fp/sensors/rawlog_io.h"

namespace fp {

const OptionTable<CarmenOptions>& CarmenOptions::Table() {
  static const OptionTable<CarmenOptions> table{{
      RealKey("max_range", &CarmenOptions::max_range, Interval('(', 0, kMaxLaserRange, ']'),
              "rawlog_io.h kMaxLaserRange: no laser reaches farther"),
  }};
  return table;
}

void CarmenOptions::Validate() const {
  Table().Validate(*this);
}

SimulatorConfig LoadSimulatorConfig(const std::string& path) {
  SimulatorConfig c;
  if (path.empty()) return c;
  ReadConfigFile(path, FormatSimulatorConfig(SimulatorConfig()),
                 [&c](const mrpt::config::CConfigFileBase& ini) { LoadSections(ini, c); });
  return c;
}

std::string FormatSimulatorConfig(const SimulatorConfig& c) {
  return FormatSections(c);
}

std::shared_ptr<mrpt::obs::CSensoryFrame> SenseAt(const FloorplanWorld& world, const Pose2D& robot,
                                                  const SimulatorConfig& config,
                                                  const std::vector<Person>& people,
                                                  double timestamp, std::mt19937& rng) {
  const auto stamp = mrpt::Clock::fromDouble(timestamp);
  auto front = SimulateScan(world, robot, Pose2D{config.laser.front_x, 0.0, 0.0}, kLaserFrontLabel,
                            config.laser, people, rng);
  auto rear = SimulateScan(world, robot, Pose2D{config.laser.rear_x, 0.0, M_PI}, kLaserRearLabel,
                           config.laser, people, rng);
  const RgbImage pano = RenderPanorama(world, robot, config.camera, people, rng);
  auto camera = MakeImageObservation(pano, kCameraPanoLabel, config.camera.camera_height);
  front->timestamp = stamp;
  rear->timestamp = stamp;
  camera->timestamp = stamp;
  auto frame = std::make_shared<mrpt::obs::CSensoryFrame>();
  frame->insert(front);
  frame->insert(rear);
  frame->insert(camera);
  if (config.omni.enabled) {
    auto omni = MakeImageObservation(PanoramaToOmni(pano, config.omni), kCameraOmniLabel,
                                     config.camera.camera_height);
    omni->timestamp = stamp;
    frame->insert(omni);
  }
  return frame;
}

}  // namespace fp
