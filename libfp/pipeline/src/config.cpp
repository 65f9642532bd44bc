#include "fp/pipeline/config.h"

#include <mrpt/config/CConfigFileMemory.h>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/ini_schema.h"

namespace fp {

Config LoadConfig(const std::string& path) {
  Config c;
  if (path.empty()) return c;
  ReadConfigFile(path, FormatConfig(Config()), [&c](const mrpt::config::CConfigFileBase& ini) {
    c.uncertainty.loadFromConfigFile(ini, UncertaintyModel::kSection);
    c.fingerprint.loadFromConfigFile(ini, FingerprintBuilderOptions::kSection);
    c.matching.loadFromConfigFile(ini, CostOptions::kSection);
    c.rawlog.loadFromConfigFile(ini, RawlogOptions::kSection);
    c.laser.loadFromConfigFile(ini, LaserOptions::kSection);
    c.panorama.loadFromConfigFile(ini, PanoramaOptions::kSection);
    c.camera.loadFromConfigFile(ini, VisionOptions::kSection);
    c.extract.loadFromConfigFile(ini, ExtractOptions::kSection);
    c.topology.loadFromConfigFile(ini, PlaceTopologyOptions::kSection);
    c.events.loadFromConfigFile(ini, PlaceEventOptions::kSection);
    c.localization.loadFromConfigFile(ini, LocalizationOptions::kSection);
    c.mapping.loadFromConfigFile(ini, MapUpdateOptions::kSection);
  });
  return c;
}

std::string FormatConfig(const Config& c) {
  mrpt::config::CConfigFileMemory ini;
  c.uncertainty.saveToConfigFile(ini, UncertaintyModel::kSection);
  c.fingerprint.saveToConfigFile(ini, FingerprintBuilderOptions::kSection);
  c.matching.saveToConfigFile(ini, CostOptions::kSection);
  c.rawlog.saveToConfigFile(ini, RawlogOptions::kSection);
  c.laser.saveToConfigFile(ini, LaserOptions::kSection);
  c.panorama.saveToConfigFile(ini, PanoramaOptions::kSection);
  c.camera.saveToConfigFile(ini, VisionOptions::kSection);
  c.extract.saveToConfigFile(ini, ExtractOptions::kSection);
  c.topology.saveToConfigFile(ini, PlaceTopologyOptions::kSection);
  c.events.saveToConfigFile(ini, PlaceEventOptions::kSection);
  c.localization.saveToConfigFile(ini, LocalizationOptions::kSection);
  c.mapping.saveToConfigFile(ini, MapUpdateOptions::kSection);
  std::string out;
  ini.getContent(out);
  return out;
}

PlaceExtractorOptions Config::Extraction() const {
  return {uncertainty, fingerprint, rawlog, laser, panorama, camera, extract};
}

PlaceEventSourceOptions Config::PlaceEvents() const {
  return {Extraction(), topology, events, matching};
}

std::string WithUncertainty(const std::string& base_path, const UncertaintyModel& uncertainty) {
  mrpt::config::CConfigFileMemory ini;
  ini.setContent(base_path.empty() ? FormatConfig(Config()) : ReadWholeFile(base_path));
  uncertainty.saveToConfigFile(ini, UncertaintyModel::kSection);
  std::string content;
  ini.getContent(content);
  return content;
}

}  // namespace fp
