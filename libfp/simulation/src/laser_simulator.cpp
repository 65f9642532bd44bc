// Laser scans cast against a floor-plan world (see the header).
#include "fp/simulation/laser_simulator.h"

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <algorithm>
#include <cmath>

#include "fp/common/error.h"

namespace fp {

void SimulatedLaserOptions::Validate() const {
  const auto fail = [](const std::string& key, double v, const char* need) {
    throw Error("[simulated_laser] " + key + "=" + std::to_string(v) + ": " + need);
  };
  if (rays < 2) fail("rays", rays, "must be >= 2");
  if (!(max_range > 0.0)) fail("max_range", max_range, "must be > 0");
  if (!(range_noise >= 0.0)) fail("range_noise", range_noise, "must be >= 0");
  if (!(dropout_probability >= 0.0 && dropout_probability <= 1.0))
    fail("dropout_probability", dropout_probability, "must be in [0, 1]");
  if (!(intensity_noise >= 0.0)) fail("intensity_noise", intensity_noise, "must be >= 0");
}

void SimulatedLaserOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c,
                                               const std::string& s) {
  rays = c.read_int(s, "rays", rays);
  max_range = c.read_double(s, "max_range", max_range);
  range_noise = c.read_double(s, "range_noise", range_noise);
  dropout_probability = c.read_double(s, "dropout_probability", dropout_probability);
  intensity_wall = c.read_int(s, "intensity_wall", intensity_wall);
  intensity_reflector = c.read_int(s, "intensity_reflector", intensity_reflector);
  intensity_noise = c.read_double(s, "intensity_noise", intensity_noise);
  front_x = c.read_double(s, "front_x", front_x);
  rear_x = c.read_double(s, "rear_x", rear_x);
  Validate();
}

void SimulatedLaserOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c,
                                             const std::string& s) const {
  c.write(s, "rays", rays);
  c.write(s, "max_range", max_range);
  c.write(s, "range_noise", range_noise);
  c.write(s, "dropout_probability", dropout_probability);
  c.write(s, "intensity_wall", intensity_wall);
  c.write(s, "intensity_reflector", intensity_reflector);
  c.write(s, "intensity_noise", intensity_noise);
  c.write(s, "front_x", front_x);
  c.write(s, "rear_x", rear_x);
}

std::shared_ptr<mrpt::obs::CObservation2DRangeScan> SimulateScan(
    const FloorplanWorld& world, const Pose2& robot, const Pose2& sensor, const std::string& label,
    const SimulatedLaserOptions& o, const std::vector<Person>& people, std::mt19937& rng) {
  auto scan = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
  scan->sensorLabel = label;
  scan->aperture = static_cast<float>(M_PI);
  scan->rightToLeft = true;
  scan->maxRange = static_cast<float>(o.max_range);
  scan->stdError = static_cast<float>(o.range_noise);
  scan->sensorPose = mrpt::poses::CPose3D(sensor.x, sensor.y, 0.0, sensor.phi, 0.0, 0.0);
  scan->resizeScan(static_cast<std::size_t>(o.rays));
  scan->setScanHasIntensity(true);
  const double c = std::cos(robot.phi), s = std::sin(robot.phi);
  const double sx = robot.x + c * sensor.x - s * sensor.y;
  const double sy = robot.y + s * sensor.x + c * sensor.y;
  std::normal_distribution<double> range_noise(0.0, 1.0), intensity_noise(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < o.rays; ++i) {
    const double local = -0.5 * M_PI + M_PI * i / (o.rays - 1);
    const RayHit hit = world.CastRay(sx, sy, robot.phi + sensor.phi + local, o.max_range, people);
    // Draw every random number for every ray so that one option does not shift the others.
    const double rn = range_noise(rng), in = intensity_noise(rng), drop = unit(rng);
    const double r = hit.range + o.range_noise * rn;
    const bool valid = hit.hit && drop >= o.dropout_probability && r > 0.0 && r < o.max_range;
    scan->setScanRange(i, valid ? static_cast<float>(r) : static_cast<float>(o.max_range));
    scan->setScanRangeValidity(i, valid);
    const int base = world.IsReflector(hit.cell) ? o.intensity_reflector : o.intensity_wall;
    const int value = valid ? static_cast<int>(std::lround(base + o.intensity_noise * in)) : 0;
    scan->setScanIntensity(i, std::max(0, value));
  }
  return scan;
}

}  // namespace fp
