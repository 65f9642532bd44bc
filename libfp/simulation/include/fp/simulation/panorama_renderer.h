// The panoramic camera of the paper's robot (Tapus et al. 2004, §2), simulated: a 360°
// equirectangular image rendered column by column by ray casting on the floor plan. Column c
// looks at bearing fp::PanoramaGeometry{}.ColumnToBearing(c, W) (centre column = robot front,
// columns turning clockwise), so the camera feature extractor reads bearings back with the same
// convention. Row r looks at elevation (0.5 − (r + 0.5)/H)·π. Each column shows the hit wall
// stretch's colour between the floor and wall_height (shaded with distance), the ceiling above
// and the floor below; furniture (changed plan) and people are drawn to their heights in front;
// a realistic world's decorations (posters, windows, door frames) over their heights of the
// wall. Lit from the ceiling, walls may darken towards the floor (vertical_shading); the image
// may be blurred (blur_sigma) before the sensor noise (pixel_noise).
// Per image, exposure (a log-normal gain) and a hue shift are drawn from the noise options, so
// the camera features see the lighting changes of real panoramas (docs/design.md "Features and
// fingerprints"; "Data and evaluation").
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "fp/common/option_table.h"
#include "fp/simulation/floorplan_world.h"

namespace mrpt::obs {
class CObservationImage;
}

namespace fp {

/// Camera parameters; INI section [simulated_camera] (fp-extract's [camera] is another thing).
struct CameraOptions : public TableOptions<CameraOptions> {
  static constexpr const char* kSection = "simulated_camera";
  int width = 512;                 ///< width: panorama columns (> 0)
  int height = 256;                ///< height: panorama rows (> 0)
  double camera_height = 1.0;      ///< camera_height: above the floor (m)
  double wall_height = 2.5;        ///< wall_height: floor to ceiling (m)
  double person_height = 1.7;      ///< person_height: moving occluders' height (m)
  double max_range = 40.0;         ///< max_range: rays farther see a dark background (m)
  double shading_distance = 10.0;  ///< shading_distance: brightness × 1/(1 + d/this)
  double gain = 1.0;               ///< gain: global brightness factor (lighting change)
  double hue_shift_deg = 0.0;      ///< hue_shift_deg: global hue shift (lighting colour)
  double exposure_noise = 0.05;    ///< exposure_noise: std. dev. of log(gain) per image
  double hue_noise_deg = 2.0;      ///< hue_noise_deg: std. dev. of a per-image hue shift
  double pixel_noise = 0.0;        ///< pixel_noise: std. dev. of per-pixel noise (grey levels)
  double vertical_shading = 0.0;   ///< vertical_shading: walls darker by this at the floor
  double blur_sigma = 0.0;         ///< blur_sigma: Gaussian optical blur (pixels), before noise

  /// Throws fp::Error naming the first invalid key.
  void Validate() const;
  /// Its INI keys, which TableOptions loads strictly and saves exactly.
  static const OptionTable<CameraOptions>& Table();
};

/// An 8-bit RGB image, row-major, 3 bytes per pixel.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
  /// Pointer to pixel (col, row): R, G, B.
  const std::uint8_t* at(int col, int row) const { return &rgb[3 * (row * width + col)]; }
};

/// The panorama seen by a camera at `robot` (map frame; the camera sits on the robot's origin),
/// with noise drawn from `rng`.
RgbImage RenderPanorama(const FloorplanWorld& world, const Pose2D& robot,
                        const CameraOptions& options, const std::vector<Person>& people,
                        std::mt19937& rng);

/// `image` as an MRPT CObservationImage labelled `label` (camera pose: robot origin, height
/// camera_height; cameraParams: the image size, fx = fy = width/2π pixels per radian, principal
/// point at the centre, no distortion); its timestamp is left for the caller.
std::shared_ptr<mrpt::obs::CObservationImage> MakeImageObservation(const RgbImage& image,
                                                                   const std::string& label,
                                                                   double camera_height);
/// The same for an 8-bit BGR image (a photo: fp-simulate --photos).
std::shared_ptr<mrpt::obs::CObservationImage> MakeImageObservation(const cv::Mat& bgr,
                                                                   const std::string& label,
                                                                   double camera_height);

}  // namespace fp
