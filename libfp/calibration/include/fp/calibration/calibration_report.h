// fp-calibrate's report: per feature type the number of samples, the log-likelihood before and
// after the fit, the bounds, and the reliability tables (JSON and text), and a PNG of each
// fitted curve u(value) over the binned re-observation rates.
#pragma once

#include <string>
#include <vector>

#include "fp/calibration/calibration.h"

namespace fp {

std::string FormatCalibrationJson(const std::vector<TypeCalibration>& types);
std::string FormatCalibrationText(const std::vector<TypeCalibration>& types);

/// One panel per type: the samples binned by value (observed re-observation rate, dot size
/// by count), the curve before (grey) and after (blue) the fit. `samples` holds every type's.
std::string RenderCalibrationPng(const std::vector<TypeCalibration>& types,
                                 const std::vector<ReobservationSample>& samples);

}  // namespace fp
