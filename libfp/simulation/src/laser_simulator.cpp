// Laser scans cast against a floor-plan world (see the header).
#include "fp/simulation/laser_simulator.h"

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <algorithm>
#include <cmath>

#include "fp/common/error.h"
#include "fp/sensors/rawlog_io.h"

namespace fp {

const OptionTable<SimulatedLaserOptions>& SimulatedLaserOptions::Table() {
  using O = SimulatedLaserOptions;
  static const OptionTable<O> table{{
      IntegerKey("rays", &O::rays, Interval('[', 2, kMaxRays, ']')),
      RealKey("max_range", &O::max_range, Interval('(', 0, kMaxLaserRange, ']'),
              "rawlog_io.h kMaxLaserRange: no laser reaches farther"),
      RealKey("range_noise", &O::range_noise, AtLeast(0)),
      RealKey("dropout_probability", &O::dropout_probability, Interval('[', 0, 1, ']')),
      IntegerKey("intensity_wall", &O::intensity_wall),
      IntegerKey("intensity_reflector", &O::intensity_reflector),
      RealKey("intensity_noise", &O::intensity_noise, AtLeast(0)),
      RealKey("front_x", &O::front_x),
      RealKey("rear_x", &O::rear_x),
  }};
  return table;
}

void SimulatedLaserOptions::Validate() const {
  Table().Validate(*this);
}

std::shared_ptr<mrpt::obs::CObservation2DRangeScan> SimulateScan(
    const FloorplanWorld& world, const Pose2D& robot, const Pose2D& sensor,
    const std::string& label, const SimulatedLaserOptions& o, const std::vector<Person>& people,
    std::mt19937& rng) {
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
