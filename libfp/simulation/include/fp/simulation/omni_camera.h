// A catadioptric omnidirectional image with an equiangular mirror (the paper's camera,
// Tapus et al. 2004, §2; docs/design.md "Features and fingerprints": "each pixel covers the same
// view angle"), made from an unwrapped panorama so that the camera extractor's unwrapping path can
// be tested against the panorama it should recover.
//
// Model, seen from above with the robot's front at the top of the image: the pixel of robot
// bearing β (counter-clockwise from the front) and elevation e is
//   u = cx − ρ sin β,   v = cy − ρ cos β,
//   ρ = r_in + (e − e_min) / (e_max − e_min) · (r_out − r_in)      (equiangular: ρ linear in e)
// with (cx, cy) the image centre, r_in/r_out = inner/outer radius × size/2. Pixels inside r_in
// (the camera's own reflection) and outside r_out are black.
#pragma once

#include <string>

#include "fp/common/option_table.h"
#include "fp/simulation/panorama_renderer.h"

namespace fp {

/// The mirror model and whether to make the image; INI section [omni].
struct OmniOptions : public TableOptions<OmniOptions> {
  static constexpr const char* kSection = "omni";
  bool enabled = false;              ///< enabled: add a CAMERA_OMNI image to every frame
  int size = 480;                    ///< size: the square image's side (pixels)
  double min_elevation_deg = -45.0;  ///< min_elevation_deg: elevation at the inner radius
  double max_elevation_deg = 30.0;   ///< max_elevation_deg: elevation at the outer radius
  double inner_radius = 0.15;        ///< inner_radius: r_in as a fraction of size/2
  double outer_radius = 0.95;        ///< outer_radius: r_out as a fraction of size/2

  /// The pixel (u, v) (fractional, pixel centres at integers) of a robot bearing and elevation
  /// (radians); false if the elevation is outside [min, max].
  bool Project(double bearing, double elevation, double& u, double& v) const;
  /// Bearing in [0, 2π) and elevation of pixel (u, v); false outside the mirror ring.
  bool Unproject(double u, double v, double& bearing, double& elevation) const;

  /// Throws fp::Error naming the first invalid key.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<OmniOptions>& Table();
};

/// The omni image of an unwrapped 360° panorama (columns as fp::PanoramaGeometry defaults, row r
/// at elevation (0.5 − (r + 0.5)/H)·π), sampled bilinearly.
RgbImage PanoramaToOmni(const RgbImage& panorama, const OmniOptions& options);

}  // namespace fp
