// Equiangular catadioptric images from panoramas (see the header).
#include "fp/simulation/omni_camera.h"

#include <algorithm>
#include <cmath>

#include "fp/common/error.h"
#include "fp/model/feature.h"
#include "fp/sensors/panorama_geometry.h"

namespace fp {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

bool OmniOptions::Project(double bearing, double elevation, double& u, double& v) const {
  const double e_min = min_elevation_deg * kDeg, e_max = max_elevation_deg * kDeg;
  if (elevation < e_min || elevation > e_max) return false;
  const double half = 0.5 * size;
  const double rho =
      half * (inner_radius + (elevation - e_min) / (e_max - e_min) * (outer_radius - inner_radius));
  const double c = half - 0.5;  // centre between the two middle pixels
  u = c - rho * std::sin(bearing);
  v = c - rho * std::cos(bearing);
  return true;
}

bool OmniOptions::Unproject(double u, double v, double& bearing, double& elevation) const {
  const double half = 0.5 * size, c = half - 0.5;
  const double du = c - u, dv = c - v;
  const double rho = std::hypot(du, dv) / half;
  if (rho < inner_radius || rho > outer_radius) return false;
  const double e_min = min_elevation_deg * kDeg, e_max = max_elevation_deg * kDeg;
  elevation = e_min + (rho - inner_radius) / (outer_radius - inner_radius) * (e_max - e_min);
  bearing = WrapBearing(std::atan2(du, dv));
  return true;
}

const OptionTable<OmniOptions>& OmniOptions::Table() {
  using O = OmniOptions;
  static const OptionTable<O> table{{
      BoolKey("enabled", &O::enabled),
      IntegerKey("size", &O::size, Interval('[', 16, 8192, ']')),
      RealKey("min_elevation_deg", &O::min_elevation_deg, Above(-90)),
      RealKey("max_elevation_deg", &O::max_elevation_deg, Below(90)),
      RealKey("inner_radius", &O::inner_radius, AtLeast(0)),
      RealKey("outer_radius", &O::outer_radius, AtMost(1)),
  }};
  return table;
}

void OmniOptions::Validate() const {
  Table().Validate(*this);
  Table().RequireBelow(*this, "min_elevation_deg", "max_elevation_deg");
  Table().RequireBelow(*this, "inner_radius", "outer_radius");
}

RgbImage PanoramaToOmni(const RgbImage& pano, const OmniOptions& o) {
  RgbImage out;
  out.width = o.size;
  out.height = o.size;
  out.rgb.assign(static_cast<std::size_t>(3) * o.size * o.size, 0);
  const PanoramaGeometry geometry;
  const int w = pano.width, h = pano.height;
  for (int v = 0; v < o.size; ++v) {
    for (int u = 0; u < o.size; ++u) {
      double bearing = 0, elevation = 0;
      if (!o.Unproject(u, v, bearing, elevation)) continue;
      // Fractional panorama pixel; columns wrap around, rows clamp.
      const double x = geometry.BearingToColumn(bearing, w);
      const double y = std::clamp((0.5 - elevation / M_PI) * h - 0.5, 0.0, h - 1.0);
      const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
      const double fx = x - x0, fy = y - y0;
      const int x1 = (x0 + 1) % w, y1 = std::min(y0 + 1, h - 1);
      std::uint8_t* dst = &out.rgb[3 * (static_cast<std::size_t>(v) * o.size + u)];
      for (int k = 0; k < 3; ++k) {
        const double top = (1 - fx) * pano.at(x0 % w, y0)[k] + fx * pano.at(x1, y0)[k];
        const double bottom = (1 - fx) * pano.at(x0 % w, y1)[k] + fx * pano.at(x1, y1)[k];
        dst[k] = static_cast<std::uint8_t>(
            std::clamp(std::lround((1 - fy) * top + fy * bottom), 0L, 255L));
      }
    }
  }
  return out;
}

}  // namespace fp
