#include "fp/sensors/panorama_geometry.h"

#include <cmath>

#include "fp/model/feature.h"

namespace fp {

double PanoramaGeometry::ColumnToBearing(double column, int width) const {
  const double w = static_cast<double>(width);
  return WrapBearing(azimuth_offset - direction * 2.0 * M_PI * (column + 0.5 - 0.5 * w) / w);
}

double PanoramaGeometry::BearingToColumn(double bearing, int width) const {
  const double w = static_cast<double>(width);
  // Solve bearing = offset − dir·2π(c + 0.5 − W/2)/W for c, then wrap into [0, W).
  const double turn = WrapBearing(direction * (azimuth_offset - bearing));  // [0, 2π)
  double c = turn / (2.0 * M_PI) * w + 0.5 * w - 0.5;
  c = std::fmod(c, w);
  if (c < 0) c += w;
  return c;
}

}  // namespace fp
