// The tools' configuration: one MRPT INI file whose sections configure each stage. Every app
// ships a commented sample (apps/<tool>/<tool>.ini) that lists every key with its default.
#pragma once

#include <string>

#include "fp/cost_model.h"
#include "fp/fingerprint_builder.h"
#include "fp/uncertainty.h"
// Extraction (issue 4): sensors → features.
#include "fp/camera_options.h"
#include "fp/extract_options.h"
#include "fp/laser_features.h"
#include "fp/rawlog_io.h"
// Localization and mapping (topo-slam).
#include "fp/fingerprint_update.h"
#include "fp/place_events.h"
#include "fp/place_topology.h"
#include "fp/pomdp.h"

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
  PlaceTopologyOptions topology;     ///< [topology]
  PlaceEventOptions events;          ///< [events]
  LocalizationOptions localization;  ///< [localization]
  MapUpdateOptions mapping;          ///< [mapping]
};

/// Defaults overridden by the INI file at `path`; an empty path gives the defaults. Throws
/// fp::Error "PATH: reason" for a missing file, an unknown section or key (a typo would
/// otherwise be silently ignored) or an invalid value (naming the key).
Config LoadConfig(const std::string& path);

/// The configuration as INI text (every key, as loaded), e.g. to record what a run used.
std::string FormatConfig(const Config& config);

}  // namespace fp
