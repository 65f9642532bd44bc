// Column-by-column panorama rendering on a floor plan (see the header).
#include "fp/simulation/panorama_renderer.h"

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationImage.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "fp/common/error.h"
#include "fp/sensors/panorama_geometry.h"
#include "fp/simulation/colour.h"

namespace fp {

const OptionTable<CameraOptions>& CameraOptions::Table() {
  using O = CameraOptions;
  static const OptionTable<O> table{{
      IntegerKey("width", &O::width, Interval('[', 8, 8192, ']')),
      IntegerKey("height", &O::height, Interval('[', 4, 8192, ']')),
      RealKey("camera_height", &O::camera_height, Above(0)),
      RealKey("wall_height", &O::wall_height, Above(0)),
      RealKey("person_height", &O::person_height, Above(0)),
      RealKey("max_range", &O::max_range, Above(0)),
      RealKey("shading_distance", &O::shading_distance, Above(0)),
      RealKey("gain", &O::gain, Above(0)),
      RealKey("hue_shift_deg", &O::hue_shift_deg),
      RealKey("exposure_noise", &O::exposure_noise, AtLeast(0)),
      RealKey("hue_noise_deg", &O::hue_noise_deg, AtLeast(0)),
      RealKey("pixel_noise", &O::pixel_noise, AtLeast(0)),
      RealKey("vertical_shading", &O::vertical_shading, Interval('[', 0, 1, ']')),
      RealKey("blur_sigma", &O::blur_sigma, Interval('[', 0, 20, ']')),
  }};
  return table;
}

void CameraOptions::Validate() const {
  Table().Validate(*this);
  Table().RequireBelow(*this, "camera_height", "wall_height");
}

namespace {

using Rgb = std::array<std::uint8_t, 3>;

// A vertical span [bottom, top] (heights above the floor, m) at distance d with a colour.
struct Span {
  double d = 0.0;
  double bottom = 0.0;
  double top = 0.0;
  Rgb rgb{};
};

Rgb Shade(const Rgb& rgb, double factor) {
  Rgb out;
  for (int k = 0; k < 3; ++k) {
    out[k] = static_cast<std::uint8_t>(std::clamp(std::lround(rgb[k] * factor), 0L, 255L));
  }
  return out;
}

}  // namespace

RgbImage RenderPanorama(const FloorplanWorld& world, const Pose2D& robot, const CameraOptions& o,
                        const std::vector<Person>& people, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double gain = o.gain * std::exp(o.exposure_noise * normal(rng));
  const double hue_shift = o.hue_shift_deg + o.hue_noise_deg * normal(rng);
  // h: the height (m) of the point seen; walls lit from the ceiling darken towards the floor.
  const auto tint = [&](const Rgb& rgb, double d, double h) {
    auto hsv = RgbToHsv(rgb);
    const double height = std::clamp(h / o.wall_height, 0.0, 1.0);
    const double shade =
        gain / (1.0 + d / o.shading_distance) * (1.0 - o.vertical_shading * (1.0 - height));
    return HsvToRgb(hsv[0] + hue_shift, hsv[1], std::min(1.0, hsv[2] * shade));
  };
  const Rgb ceiling = Shade({225, 225, 220}, std::min(1.0, gain));
  const Rgb floor = Shade({95, 85, 75}, std::min(1.0, gain));
  const Rgb background{10, 10, 10};

  RgbImage img;
  img.width = o.width;
  img.height = o.height;
  img.rgb.assign(static_cast<std::size_t>(3) * o.width * o.height, 0);
  const PanoramaGeometry geometry;
  const double hc = o.camera_height;
  std::vector<Span> spans;
  for (int col = 0; col < o.width; ++col) {
    const double angle = robot.phi + geometry.ColumnToBearing(col, o.width);
    spans.clear();
    // Front to back: people, furniture, then the wall behind them.
    const RayHit first = world.CastRay(robot.x, robot.y, angle, o.max_range, people, true);
    if (first.person >= 0) {
      spans.push_back({first.range, 0.0, o.person_height, people[first.person].rgb});
    }
    const RayHit solid =
        first.person >= 0 ? world.CastRay(robot.x, robot.y, angle, o.max_range, {}, true) : first;
    if (solid.hit && world.IsFurniture(solid.cell)) {
      spans.push_back(
          {solid.range, 0.0, world.options().furniture_height, world.CellColour(solid.cell)});
    }
    const RayHit wall = (solid.hit && world.IsFurniture(solid.cell))
                            ? world.CastRay(robot.x, robot.y, angle, o.max_range, {}, false)
                            : solid;
    const bool has_wall = wall.hit;
    if (has_wall) {
      if (const Decoration* deco = world.DecorationAt(wall.cell)) {
        spans.push_back({wall.range, deco->bottom, std::min(deco->top, o.wall_height), deco->rgb});
      }
      spans.push_back({wall.range, 0.0, o.wall_height, world.CellColour(wall.cell)});
    }
    for (int row = 0; row < o.height; ++row) {
      const double elev = (0.5 - (row + 0.5) / o.height) * M_PI;
      const double tan_e = std::tan(elev);
      Rgb px = background;
      bool done = false;
      for (const Span& s : spans) {
        const double h = hc + s.d * tan_e;  // height at which this row meets the span's plane
        if (h >= s.bottom && h <= s.top) {
          px = tint(s.rgb, s.d, h);
          done = true;
          break;
        }
      }
      if (!done) {
        if (elev > 0) {
          // Above the horizon: the ceiling if it is reached before max_range (or the wall).
          const double d_ceiling = (o.wall_height - hc) / tan_e;
          px = (has_wall || d_ceiling < o.max_range) ? ceiling : background;
        } else if (elev < 0) {
          const double d_floor = -hc / tan_e;
          px = (has_wall || d_floor < o.max_range) ? floor : background;
        }
      }
      std::uint8_t* out = &img.rgb[3 * (static_cast<std::size_t>(row) * o.width + col)];
      for (int k = 0; k < 3; ++k) out[k] = px[k];
    }
  }
  // Optics, then the sensor: blur (columns wrap around: the image is a full turn), then noise,
  // drawn column by column with or without blur (the blur draws nothing), so that an image's
  // noise does not depend on blur_sigma.
  if (o.blur_sigma > 0.0) {
    const cv::Mat view(o.height, o.width, CV_8UC3, img.rgb.data());
    const int pad = std::min(o.width, static_cast<int>(std::ceil(3.0 * o.blur_sigma)) + 1);
    cv::Mat wrapped, blurred;
    cv::copyMakeBorder(view, wrapped, 0, 0, pad, pad, cv::BORDER_WRAP);
    cv::GaussianBlur(wrapped, blurred, cv::Size(0, 0), o.blur_sigma, o.blur_sigma,
                     cv::BORDER_REFLECT);
    blurred(cv::Rect(pad, 0, o.width, o.height)).copyTo(view);
  }
  for (int col = 0; col < o.width; ++col) {
    for (int row = 0; row < o.height; ++row) {
      std::uint8_t* out = &img.rgb[3 * (static_cast<std::size_t>(row) * o.width + col)];
      for (int k = 0; k < 3; ++k) {
        const double v = out[k] + o.pixel_noise * normal(rng);
        out[k] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
  return img;
}

std::shared_ptr<mrpt::obs::CObservationImage> MakeImageObservation(const RgbImage& image,
                                                                   const std::string& label,
                                                                   double camera_height) {
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) {
      const std::uint8_t* p = image.at(c, r);
      auto& q = bgr.at<cv::Vec3b>(r, c);
      q[0] = p[2];
      q[1] = p[1];
      q[2] = p[0];
    }
  }
  return MakeImageObservation(bgr, label, camera_height);
}

std::shared_ptr<mrpt::obs::CObservationImage> MakeImageObservation(const cv::Mat& bgr,
                                                                   const std::string& label,
                                                                   double camera_height) {
  auto obs = std::make_shared<mrpt::obs::CObservationImage>();
  obs->sensorLabel = label;
  obs->cameraPose = mrpt::poses::CPose3D(0.0, 0.0, camera_height, 0.0, 0.0, 0.0);
  obs->image = mrpt::img::CImage(bgr, mrpt::img::DEEP_COPY);
  // Not a pinhole camera: the size is the image's, the "focal length" is pixels per radian
  // along the image's width and the principal point its centre (no distortion).
  obs->cameraParams.ncols = static_cast<std::uint32_t>(bgr.cols);
  obs->cameraParams.nrows = static_cast<std::uint32_t>(bgr.rows);
  const double f = bgr.cols / (2.0 * M_PI);
  obs->cameraParams.setIntrinsicParamsFromValues(f, f, 0.5 * bgr.cols, 0.5 * bgr.rows);
  obs->cameraParams.dist.fill(0.0);
  return obs;
}

}  // namespace fp
