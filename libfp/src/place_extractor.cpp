#include "fp/place_extractor.h"

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/obs/CObservationImage.h>

#include <cmath>

#include "fp/error.h"

namespace fp {

PlaceExtractor::PlaceExtractor(const Config& config)
    : config_(config),
      laser_(config.laser, config.uncertainty),
      vision_(config.camera, config.uncertainty),
      builder_(config.fingerprint, config.uncertainty) {
  config_.extract.Validate();
  config_.panorama.Validate();
}

std::vector<Feature> PlaceExtractor::LaserFeatures(const SensorFrame& frame) const {
  return laser_.Extract(frame.scans);
}

std::vector<Feature> PlaceExtractor::CameraFeatures(const Panorama& panorama) const {
  return vision_.Extract(panorama);
}

Fingerprint PlaceExtractor::FromFrame(const SensorFrame& frame, const std::string& source) const {
  std::vector<Feature> features;
  if (config_.extract.use_laser) features = LaserFeatures(frame);
  if (config_.extract.use_camera) {
    for (std::size_t k = 0; k < frame.images.size(); ++k) {
      const std::string where =
          source + ": frame " + std::to_string(frame.index) + " image " + std::to_string(k);
      const auto camera =
          CameraFeatures(PanoramaFromObservation(*frame.images[k], config_.panorama, where));
      features.insert(features.end(), camera.begin(), camera.end());
    }
  }
  Fingerprint fp = builder_.Build(features);
  fp.id = std::to_string(frame.index);
  return fp;
}

Fingerprint PlaceExtractor::FromPanorama(const Panorama& panorama) const {
  return builder_.Build(CameraFeatures(panorama));
}

bool PlaceEventDetector::IsPlace(const std::optional<Pose2D>& odometry) {
  if (options_.place_mode == PlaceMode::kEveryFrame) return true;
  if (!odometry) return true;
  if (first_ || !last_ ||
      std::hypot(odometry->x - last_->x, odometry->y - last_->y) >= options_.place_distance_m) {
    first_ = false;
    last_ = odometry;
    return true;
  }
  return false;
}

}  // namespace fp
