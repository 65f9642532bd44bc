// From a sensory frame to a fingerprint (paper §2.2): the laser's and the camera's features of
// one place, fused by fp::FingerprintBuilder ('f' where a corner and an edge coincide, 'n' in
// the gaps). Which frames are places is the events layer's (fp/events/).
#pragma once

#include <string>

#include "fp/model/fingerprint.h"
#include "fp/model/fingerprint_builder.h"
#include "fp/model/uncertainty.h"
#include "fp/sensors/extract_options.h"
#include "fp/sensors/laser_features.h"
#include "fp/sensors/panorama.h"
#include "fp/sensors/place_topology.h"
#include "fp/sensors/rawlog_io.h"
#include "fp/sensors/vision_features.h"

namespace fp {

/// What PlaceExtractor takes: the sections of the configuration that describe the sensors and
/// how their features become a fingerprint (fp::Config hands these parts over).
struct PlaceExtractorOptions {
  UncertaintyModel uncertainty;           ///< [uncertainty]
  FingerprintBuilderOptions fingerprint;  ///< [fingerprint]
  RawlogOptions rawlog;                   ///< [rawlog]
  LaserOptions laser;                     ///< [laser]
  PanoramaOptions panorama;               ///< [panorama]
  VisionOptions camera;                   ///< [camera]
  ExtractOptions extract;                 ///< [extract]
};

class PlaceExtractor {
 public:
  /// Throws fp::Error on invalid options.
  explicit PlaceExtractor(const PlaceExtractorOptions& options);

  /// The fingerprint of one frame (laser + camera), id = the frame index, no label/pose.
  /// `source` names the rawlog in errors (e.g. a camera image that cannot be loaded).
  Fingerprint FromFrame(const SensorFrame& frame, const std::string& source) const;
  /// The same, with the frame's scans already merged (MergeScans with options().laser), for a
  /// caller that merged them for something else (the place type).
  Fingerprint FromFrame(const SensorFrame& frame, const std::string& source,
                        const std::vector<LaserPoint>& merged_scans) const;
  /// A vision-only fingerprint of a panorama.
  Fingerprint FromPanorama(const Panorama& panorama) const;
  /// What the frame's sensors looked at: all around with a camera image, else the lasers'
  /// apertures around their headings (empty space 'n' is only inserted there).
  std::vector<FingerprintBuilder::Arc> ObservedArcs(const SensorFrame& frame) const;
  /// The lasers' apertures around their headings alone, and where they look from (what the
  /// place type is told from).
  LaserView LaserViewOf(const SensorFrame& frame) const;
  /// Laser features only / camera features only (for tests and benchmarks).
  std::vector<Feature> LaserFeatures(const SensorFrame& frame) const;
  std::vector<Feature> CameraFeatures(const Panorama& panorama) const;

  const PlaceExtractorOptions& options() const { return options_; }

 private:
  // The fingerprint from the laser features and the frame's camera images.
  Fingerprint Build(const SensorFrame& frame, const std::string& source,
                    std::vector<Feature> laser_features) const;

  PlaceExtractorOptions options_;
  LaserFeatureExtractor laser_;
  VisionFeatureExtractor vision_;
  FingerprintBuilder builder_;
};

}  // namespace fp
