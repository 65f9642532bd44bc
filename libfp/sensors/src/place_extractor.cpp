#include "fp/sensors/place_extractor.h"

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/obs/CObservationImage.h>

#include "fp/common/error.h"

namespace fp {

PlaceExtractor::PlaceExtractor(const PlaceExtractorOptions& options)
    : options_(options),
      laser_(options.laser, options.uncertainty),
      vision_(options.camera, options.uncertainty),
      builder_(options.fingerprint, options.uncertainty) {
  options_.extract.Validate();
  options_.panorama.Validate();
}

std::vector<Feature> PlaceExtractor::LaserFeatures(const SensorFrame& frame) const {
  return laser_.Extract(frame.scans);
}

std::vector<Feature> PlaceExtractor::CameraFeatures(const Panorama& panorama) const {
  return vision_.Extract(panorama);
}

std::vector<FingerprintBuilder::Arc> PlaceExtractor::ObservedArcs(const SensorFrame& frame) const {
  // A panorama sees all around; a laser sees its aperture around its heading (the offset of
  // its origin from the robot's is neglected: a few degrees at the ends of the field of view).
  if (options_.extract.use_camera && !frame.images.empty()) return {{0.0, 2.0 * M_PI}};
  return LaserViewOf(frame).arcs;
}

LaserView PlaceExtractor::LaserViewOf(const SensorFrame& frame) const {
  LaserView view;
  if (!options_.extract.use_laser) return view;
  for (const auto& scan : frame.scans) {
    const double aperture = options_.laser.aperture_override_deg > 0.0
                                ? options_.laser.aperture_override_deg * M_PI / 180.0
                                : static_cast<double>(scan->aperture);
    view.arcs.push_back({WrapBearing(scan->sensorPose.yaw() - 0.5 * aperture), aperture});
    view.x += scan->sensorPose.x() / static_cast<double>(frame.scans.size());
    view.y += scan->sensorPose.y() / static_cast<double>(frame.scans.size());
  }
  return view;
}

Fingerprint PlaceExtractor::FromFrame(const SensorFrame& frame, const std::string& source) const {
  return Build(frame, source,
               options_.extract.use_laser ? LaserFeatures(frame) : std::vector<Feature>());
}

Fingerprint PlaceExtractor::FromFrame(const SensorFrame& frame, const std::string& source,
                                      const std::vector<LaserPoint>& merged_scans) const {
  return Build(
      frame, source,
      options_.extract.use_laser ? laser_.ExtractFromPoints(merged_scans) : std::vector<Feature>());
}

Fingerprint PlaceExtractor::Build(const SensorFrame& frame, const std::string& source,
                                  std::vector<Feature> features) const {
  if (options_.extract.use_camera) {
    for (std::size_t k = 0; k < frame.images.size(); ++k) {
      const std::string where =
          source + ": frame " + std::to_string(frame.index) + " image " + std::to_string(k);
      const auto camera =
          CameraFeatures(PanoramaFromObservation(*frame.images[k], options_.panorama, where));
      features.insert(features.end(), camera.begin(), camera.end());
    }
  }
  Fingerprint fp = builder_.Build(features, ObservedArcs(frame));
  fp.id = std::to_string(frame.index);
  return fp;
}

Fingerprint PlaceExtractor::FromPanorama(const Panorama& panorama) const {
  return builder_.Build(CameraFeatures(panorama));
}

}  // namespace fp
