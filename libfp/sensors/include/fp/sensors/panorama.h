// An unwrapped 360° panorama: the camera's view around the robot with column = azimuth
// (paper §2.1: the features are extracted from an unwrapped omnidirectional image).
//
// Three sources are supported:
//  - equirectangular (ordinary 360° photos, 2:1; rows linear in elevation, horizon in the
//    middle),
//  - cylindrical (rows linear in tan(elevation), focal length W/2π; any height),
//  - catadioptric omni images, unwrapped with an equiangular mirror model (the paper's mirror:
//    every pixel covers the same view angle, so the radius in the image is linear in the
//    elevation): radius omni_inner_radius ↔ elevation omni_inner_elevation_deg, radius
//    omni_outer_radius ↔ omni_outer_elevation_deg, around (omni_center_x, omni_center_y).
//    The unwrapping is one cv::remap into an equirectangular strip.
// Columns map to bearings by fp::PanoramaGeometry (azimuth_offset_deg, direction), the
// convention the simulator renders with.
#pragma once

#include <mrpt/obs/obs_frwds.h>

#include <opencv2/core.hpp>
#include <string>

#include "fp/sensors/camera_options.h"
#include "fp/sensors/panorama_geometry.h"

namespace fp {

/// An unwrapped panorama and how its rows and columns look around the robot.
struct Panorama {
  cv::Mat image;  ///< 8-bit BGR, column = azimuth
  PanoramaGeometry geometry;
  /// Row of elevation 0 (may be fractional).
  double horizon_row = 0.0;
  /// Rows per radian of elevation (equirectangular) or the focal length in rows (cylindrical).
  double rows_per_radian = 1.0;
  /// True: row = horizon_row − rows_per_radian·tan(elevation) (cylindrical); false: linear.
  bool tangent_rows = false;

  /// The row (fractional, may be outside the image) looking at `elevation` (radians, up > 0).
  double ElevationToRow(double elevation) const;
};

/// A panorama from an 8-bit BGR (or grey) image, per the options. `source` names the image in
/// errors. Throws fp::Error for an empty image, an equirectangular one that is not 2:1, or an
/// omni image smaller than the mirror.
Panorama MakePanorama(const cv::Mat& image, const PanoramaOptions& options,
                      const std::string& source);

/// The panorama shrunk to `width` columns (cv::INTER_AREA, rows in proportion), its rows'
/// geometry scaled with it so that every elevation keeps its place; the panorama itself when
/// it is not wider than `width` (never enlarged) or `width` is 0.
Panorama ShrinkPanorama(const Panorama& panorama, int width);

/// Loads an image file (JPEG, PNG, ...) as 8-bit BGR; throws fp::Error naming the file when it
/// is missing or not an image.
cv::Mat LoadImageFile(const std::string& path);

/// The panorama of a rawlog camera observation (its image, external or embedded). Throws
/// fp::Error naming `source` when the image cannot be loaded.
Panorama PanoramaFromObservation(const mrpt::obs::CObservationImage& observation,
                                 const PanoramaOptions& options, const std::string& source);

}  // namespace fp
