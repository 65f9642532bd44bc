// The tools' configuration: one MRPT INI file whose sections configure each stage. Every app
// ships a commented sample (apps/<tool>/<tool>.ini) that lists every key with its default.
#pragma once

#include <string>

#include "fp/matching/cost_model.h"
#include "fp/model/fingerprint_builder.h"
#include "fp/model/uncertainty.h"
// Extraction (issue 4): sensors → features.
#include "fp/sensors/camera_options.h"
#include "fp/sensors/extract_options.h"
#include "fp/sensors/laser_features.h"
#include "fp/sensors/rawlog_io.h"
#include "fp/sensors/scan_odometry.h"
// Localization and mapping (topo-slam).
#include "fp/events/place_event_source.h"
#include "fp/events/place_events.h"
#include "fp/sensors/place_topology.h"
#include "fp/slam/fingerprint_update.h"
#include "fp/slam/pomdp.h"

namespace fp {

struct Config {
  UncertaintyModel uncertainty;           ///< [uncertainty]
  FingerprintBuilderOptions fingerprint;  ///< [fingerprint]
  CostOptions matching;                   ///< [matching]
  // Feature extraction (fp-extract).
  RawlogOptions rawlog;      ///< [rawlog]
  LaserOptions laser;        ///< [laser]
  PanoramaOptions panorama;  ///< [panorama]
  VisionOptions camera;      ///< [camera]
  ExtractOptions extract;    ///< [extract]
  // Localization and mapping (topo-slam).
  PlaceTopologyOptions topology;      ///< [topology]
  PlaceEventOptions events;           ///< [events]
  ScanOdometryOptions scan_odometry;  ///< [scan_odometry]
  LocalizationOptions localization;   ///< [localization]
  MapUpdateOptions mapping;           ///< [mapping]

  /// The parts that the components take (each takes only its own options).
  PlaceExtractorOptions Extraction() const;
  PlaceEventSourceOptions PlaceEvents() const;

  /// visit(options) for each section's options struct, in file order (ini_schema.h).
  template <class Self, class Visit>
  static void VisitSections(Self& c, Visit&& visit) {
    visit(c.uncertainty);
    visit(c.fingerprint);
    visit(c.matching);
    visit(c.rawlog);
    visit(c.laser);
    visit(c.panorama);
    visit(c.camera);
    visit(c.extract);
    visit(c.topology);
    visit(c.events);
    visit(c.scan_odometry);
    visit(c.localization);
    visit(c.mapping);
  }
};

/// Defaults overridden by the INI file at `path`; an empty path gives the defaults. Throws
/// fp::Error "PATH: reason" for a missing file, an unknown section or key (a typo would
/// otherwise be silently ignored) or an invalid value (naming the key).
Config LoadConfig(const std::string& path);

/// The configuration as INI text (every key, as loaded), e.g. to record what a run used.
std::string FormatConfig(const Config& config);

/// The INI text of the base config file `base_path` (the default config when empty) with its
/// [uncertainty] section replaced by `uncertainty`, so the other sections the user set are
/// kept (fp-calibrate's output).
std::string WithUncertainty(const std::string& base_path, const UncertaintyModel& uncertainty);

}  // namespace fp
