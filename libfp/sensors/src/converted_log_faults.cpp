#include "fp/sensors/converted_log_faults.h"

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>
#include <cstdio>

namespace fp {
namespace {

// carmen2rawlog's max range of a scan whose log names none.
constexpr float kConverterMaxRange = 81.0f;

// carmen2rawlog's field of view of an n-ray FLASER or RLASER scan: its default resolution of
// 0.5° (PARAM laser_front_laser_resolution) times the rays.
constexpr double kConverterResolutionRad = 0.5 * M_PI / 180.0;

bool IsCarmenLaserLabel(const std::string& label) {
  return label == "FLASER" || label == "RLASER";
}

std::string Degrees(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", rad * 180.0 / M_PI);
  return buf;
}

}  // namespace

ConvertedLogFaults::ConvertedLogFaults(std::string path) : path_(std::move(path)) {}

void ConvertedLogFaults::FramesStampedAlike() {
  if (times_lost_) return;
  times_lost_ = true;
  warnings_.push_back(path_ +
                      ": consecutive frames stamped alike (carmen2rawlog loses a CARMEN log's "
                      "times): frames told apart by the order of the observations; a truth file "
                      "is matched line by line (ours), not by time");
}

std::shared_ptr<mrpt::obs::CObservation2DRangeScan> ConvertedLogFaults::Repair(
    std::shared_ptr<mrpt::obs::CObservation2DRangeScan> scan) {
  const std::string& label = scan->sensorLabel;
  const std::size_t n = scan->getScanSize();
  if (!IsCarmenLaserLabel(label) || n < 2) return scan;
  const double step = M_PI / static_cast<double>(n - 1);
  const bool wrong_aperture =
      std::abs(scan->aperture - kConverterResolutionRad * static_cast<double>(n)) < 1e-4 &&
      std::abs(scan->aperture - M_PI) >= 0.5 * step;
  const bool no_range = scan->maxRange == kConverterMaxRange;
  if (!wrong_aperture && !no_range) return scan;
  if (wrong_aperture && aperture_fixed_.insert(label).second) {
    warnings_.push_back(path_ + ": laser " + label + ": aperture " + Degrees(scan->aperture) +
                        "° for " + std::to_string(n) +
                        " rays (carmen2rawlog's guess of 0.5° per ray); a CARMEN " + label +
                        " scan spans 180°: read as 180° ([laser] aperture_override_deg sets "
                        "another)");
  }
  if (no_range && range_fixed_.insert(label).second) {
    warnings_.push_back(path_ + ": laser " + label +
                        ": max range 81 m (carmen2rawlog's default: the log gives none): readings "
                        "from 40 m on taken as no echo, as fp-simulate --carmen takes them");
  }
  auto fixed = std::make_shared<mrpt::obs::CObservation2DRangeScan>(*scan);
  if (wrong_aperture) fixed->aperture = static_cast<float>(M_PI);
  if (no_range) {
    const auto cut = static_cast<float>(kCarmenMaxRangeM);
    fixed->maxRange = cut;
    for (std::size_t i = 0; i < n; ++i) {
      if (fixed->getScanRange(i) >= cut) {
        fixed->setScanRange(i, cut);
        fixed->setScanRangeValidity(i, false);
      }
    }
  }
  return fixed;
}

}  // namespace fp
