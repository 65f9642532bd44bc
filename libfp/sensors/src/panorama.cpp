#include "fp/sensors/panorama.h"

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/system/filesystem.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fp/common/error.h"
#include "fp/sensors/image_file.h"

namespace fp {

namespace {
constexpr double kDeg = M_PI / 180.0;
}  // namespace

const OptionTable<PanoramaOptions>& PanoramaOptions::Table() {
  using O = PanoramaOptions;
  const OptionRange elevation = Interval('(', -90, 90, ')');
  static const OptionTable<O> table{{
      EnumerationKey("projection", &O::projection,
                     {{"equirectangular", PanoramaProjection::kEquirectangular},
                      {"cylindrical", PanoramaProjection::kCylindrical},
                      {"omni", PanoramaProjection::kOmni}}),
      RealKey("azimuth_offset_deg", &O::azimuth_offset_deg),
      IntegerKey("direction", &O::direction),
      RealKey("aspect_tolerance", &O::aspect_tolerance, Interval('[', 0, 1, ')')),
      RealKey("horizon_fraction", &O::horizon_fraction, Interval('[', 0, 1, ']')),
      RealKey("omni_center_x", &O::omni_center_x),
      RealKey("omni_center_y", &O::omni_center_y),
      RealKey("omni_inner_radius", &O::omni_inner_radius, AtLeast(0)),
      RealKey("omni_outer_radius", &O::omni_outer_radius),
      RealKey("omni_inner_elevation_deg", &O::omni_inner_elevation_deg, elevation),
      RealKey("omni_outer_elevation_deg", &O::omni_outer_elevation_deg, elevation),
      IntegerKey("omni_width", &O::omni_width, AtLeast(16)),
  }};
  return table;
}

void PanoramaOptions::Validate() const {
  Table().Validate(*this);
  if (direction != 1 && direction != -1) Table().Reject(*this, "direction", "must be +1 or -1");
  Table().RequireBelow(*this, "omni_inner_radius", "omni_outer_radius");
  if (!(std::abs(omni_outer_elevation_deg - omni_inner_elevation_deg) > 1.0)) {
    Table().Reject(*this, "omni_outer_elevation_deg",
                   "must differ from omni_inner_elevation_deg by more than 1");
  }
}

double Panorama::ElevationToRow(double elevation) const {
  return tangent_rows ? horizon_row - rows_per_radian * std::tan(elevation)
                      : horizon_row - rows_per_radian * elevation;
}

Panorama ShrinkPanorama(const Panorama& panorama, int width) {
  if (width <= 0 || panorama.image.cols <= width) return panorama;
  const int rows =
      std::max(1, static_cast<int>(std::lround(panorama.image.rows * static_cast<double>(width) /
                                               panorama.image.cols)));
  // Row r of the image spans [r, r + 1): an elevation's fractional row scales by the ratio
  // of the row counts, as the pixels' edges do.
  const double row_scale = static_cast<double>(rows) / panorama.image.rows;
  Panorama out;
  cv::resize(panorama.image, out.image, cv::Size(width, rows), 0, 0, cv::INTER_AREA);
  out.geometry = panorama.geometry;
  out.horizon_row = panorama.horizon_row * row_scale;
  out.rows_per_radian = panorama.rows_per_radian * row_scale;
  out.tangent_rows = panorama.tangent_rows;
  return out;
}

Panorama MakePanorama(const cv::Mat& input, const PanoramaOptions& options,
                      const std::string& source) {
  if (input.empty()) throw Error(source + ": empty image");
  if (input.depth() != CV_8U || (input.channels() != 1 && input.channels() != 3)) {
    throw Error(source + ": expected an 8-bit grey or colour image");
  }
  cv::Mat bgr;
  if (input.channels() == 1) {
    cv::cvtColor(input, bgr, cv::COLOR_GRAY2BGR);
  } else {
    bgr = input;
  }
  Panorama pano;
  pano.geometry.azimuth_offset = options.azimuth_offset_deg * kDeg;
  pano.geometry.direction = options.direction;
  const double w = bgr.cols, h = bgr.rows;
  switch (options.projection) {
    case PanoramaProjection::kEquirectangular: {
      const double aspect = w / h;
      if (std::abs(aspect - 2.0) > 2.0 * options.aspect_tolerance) {
        throw Error(source + ": image is " + std::to_string(bgr.cols) + "x" +
                    std::to_string(bgr.rows) +
                    ", not 2:1 as an equirectangular 360° panorama must be (set "
                    "[panorama] projection for other images)");
      }
      pano.image = bgr;
      pano.horizon_row = 0.5 * h;
      pano.rows_per_radian = h / M_PI;
      pano.tangent_rows = false;
      break;
    }
    case PanoramaProjection::kCylindrical:
      pano.image = bgr;
      pano.horizon_row = options.horizon_fraction * h;
      pano.rows_per_radian = w / (2.0 * M_PI);
      pano.tangent_rows = true;
      break;
    case PanoramaProjection::kOmni: {
      const double cx = options.omni_center_x < 0 ? 0.5 * w : options.omni_center_x;
      const double cy = options.omni_center_y < 0 ? 0.5 * h : options.omni_center_y;
      if (cx - options.omni_outer_radius < -1.0 || cy - options.omni_outer_radius < -1.0 ||
          cx + options.omni_outer_radius > w + 1.0 || cy + options.omni_outer_radius > h + 1.0) {
        throw Error(source + ": omni image " + std::to_string(bgr.cols) + "x" +
                    std::to_string(bgr.rows) +
                    " does not contain the mirror circle (omni_center_x/y, omni_outer_radius)");
      }
      const int out_w = options.omni_width;
      const double rows_per_radian = out_w / (2.0 * M_PI);
      const double el_in = options.omni_inner_elevation_deg * kDeg;
      const double el_out = options.omni_outer_elevation_deg * kDeg;
      const double el_top = std::max(el_in, el_out), el_bottom = std::min(el_in, el_out);
      const int out_h =
          std::max(2, static_cast<int>(std::lround((el_top - el_bottom) * rows_per_radian)));
      cv::Mat map_x(out_h, out_w, CV_32F), map_y(out_h, out_w, CV_32F);
      for (int r = 0; r < out_h; ++r) {
        const double el = el_top - (r + 0.5) / rows_per_radian;
        // Equiangular mirror: radius linear in elevation.
        const double radius =
            options.omni_inner_radius + (el - el_in) / (el_out - el_in) *
                                            (options.omni_outer_radius - options.omni_inner_radius);
        for (int c = 0; c < out_w; ++c) {
          // Bearing 0 = image up, counter-clockwise in the image (then offset/direction).
          const double b = pano.geometry.ColumnToBearing(c, out_w);
          map_x.at<float>(r, c) = static_cast<float>(cx - radius * std::sin(b));
          map_y.at<float>(r, c) = static_cast<float>(cy - radius * std::cos(b));
        }
      }
      cv::remap(bgr, pano.image, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
      pano.horizon_row = el_top * rows_per_radian;
      pano.rows_per_radian = rows_per_radian;
      pano.tangent_rows = false;
      break;
    }
  }
  return pano;
}

cv::Mat LoadImageFile(const std::string& path) {
  return ReadImageFile(path, "image file");
}

Panorama PanoramaFromObservation(const mrpt::obs::CObservationImage& observation,
                                 const PanoramaOptions& options, const std::string& source) {
  cv::Mat m;
  const mrpt::img::CImage& img = observation.image;
  // An image in its own file is decoded whole by MRPT (cv::imread): its size is checked first,
  // under the cap of every image read (image_file.h).
  if (img.isExternallyStored()) {
    try {
      CheckImageFilePixels(img.getExternalStorageFileAbsolutePath(), "externally stored image");
    } catch (const Error& e) {
      throw Error(source + ": " + e.what());
    }
  }
  try {
    img.asCvMat(m, mrpt::img::SHALLOW_COPY);
  } catch (const std::exception& e) {
    throw Error(source + ": cannot load the camera image: " + e.what());
  }
  if (m.empty()) throw Error(source + ": the camera image is empty (external file missing?)");
  return MakePanorama(m, options, source);
}

}  // namespace fp
