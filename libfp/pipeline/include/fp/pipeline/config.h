// The tools' configuration: one MRPT INI file whose sections configure each stage. Every app
// ships a commented sample (apps/<tool>/<tool>.ini) that lists every key with its default.
#pragma once

#include <mrpt/config/CConfigFileMemory.h>

#include <string>
#include <vector>

#include "fp/common/ini_edit.h"
#include "fp/matching/cost_model.h"
#include "fp/model/fingerprint_builder.h"
#include "fp/model/uncertainty.h"
// Extraction: sensors → features.
#include "fp/sensors/camera_options.h"
#include "fp/sensors/extract_options.h"
#include "fp/sensors/laser_features.h"
#include "fp/sensors/rawlog_io.h"
#include "fp/sensors/scan_odometry.h"
// Localization and mapping (topo-slam).
#include "fp/events/place_event_trigger.h"
#include "fp/pipeline/place_event_source.h"
#include "fp/sensors/place_topology.h"
#include "fp/slam/fingerprint_update.h"
#include "fp/slam/localization_options.h"
#include "fp/slam/map_relaxation.h"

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
  MapUpdateOptions map_update;        ///< [mapping]
  MapRelaxationOptions relaxation;    ///< [relaxation]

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
    visit(c.map_update);
    visit(c.relaxation);
  }
};

/// Defaults overridden by the INI file at `path`; an empty path gives the defaults. Throws
/// fp::Error "PATH: reason" for a missing file, an unknown section or key (a typo would
/// otherwise be silently ignored) or an invalid value (naming the key).
Config LoadConfig(const std::string& path);

/// The same over `base` instead of the defaults: the file's keys replace base's, every other
/// key keeps base's value.
Config LoadConfigOver(const std::string& path, const Config& base);

/// What fp-extract --images starts from: the defaults with apps/fp-extract/photos.ini (the
/// profile for real 360° photos, compiled in) applied. Why photos differ from the robot's
/// camera: docs/design.md "Features and fingerprints" and "The lower band".
const Config& PhotosProfile();

/// The text of apps/fp-extract/photos.ini, compiled in (as PhotosProfile() reads it).
const std::string& PhotosProfileText();

/// The configuration as INI text (every key, as loaded), e.g. to record what a run used.
std::string FormatConfig(const Config& config);

/// The commented default configuration: apps/topo-slam/topo-slam.ini (every section and key
/// with its default and what it means), compiled in.
const std::string& DefaultConfigText();

/// The INI text of the base config file `base_path` (DefaultConfigText() when empty) with the
/// values of `settings` replaced and every other line — comments included — kept
/// (ApplyIniSettings in fp/common/ini_edit.h). Throws fp::Error naming the file when it cannot
/// be read.
std::string ConfigWithSettings(const std::string& base_path,
                               const std::vector<IniSetting>& settings);

/// The keys `keys` of `options`' section with their values as the options save them (so that
/// a value written back reads exactly as loaded).
template <class Options>
std::vector<IniSetting> SectionSettings(const Options& options,
                                        const std::vector<std::string>& keys) {
  mrpt::config::CConfigFileMemory ini;
  options.saveToConfigFile(ini, Options::kSection);
  std::vector<IniSetting> out;
  for (const std::string& key : keys) {
    out.push_back({Options::kSection, key, ini.read_string(Options::kSection, key, "")});
  }
  return out;
}

/// ConfigWithSettings with every key of [uncertainty] set from `uncertainty`.
std::string WithUncertainty(const std::string& base_path, const UncertaintyModel& uncertainty);

}  // namespace fp
