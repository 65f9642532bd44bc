#include "fp/pipeline/config.h"

#include <mrpt/config/CConfigFileMemory.h>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/ini_schema.h"

namespace fp {

Config LoadConfig(const std::string& path) {
  return LoadConfigOver(path, Config());
}

Config LoadConfigOver(const std::string& path, const Config& base) {
  Config c = base;
  if (path.empty()) return c;
  ReadConfigFile(path, FormatConfig(Config()),
                 [&c](const mrpt::config::CConfigFileBase& ini) { LoadSections(ini, c); });
  return c;
}

const Config& PhotosProfile() {
  static const Config profile = [] {
    mrpt::config::CConfigFileMemory ini(PhotosProfileText());
    Config c;
    // The file is ours and tested (config_test), so an error here is a build's, not a user's.
    CheckKnownKeys(ini, FormatConfig(Config()), "apps/fp-extract/photos.ini (compiled in)");
    LoadSections(ini, c);
    return c;
  }();
  return profile;
}

std::string FormatConfig(const Config& c) {
  return FormatSections(c);
}

PlaceExtractorOptions Config::Extraction() const {
  return {uncertainty, fingerprint, rawlog, laser, panorama, camera, extract};
}

PlaceEventSourceOptions Config::PlaceEvents() const {
  return {Extraction(), topology, events, matching};
}

std::string ConfigWithSettings(const std::string& base_path,
                               const std::vector<IniSetting>& settings) {
  return ApplyIniSettings(base_path.empty() ? DefaultConfigText() : ReadWholeFile(base_path),
                          settings);
}

std::string WithUncertainty(const std::string& base_path, const UncertaintyModel& uncertainty) {
  mrpt::config::CConfigFileMemory ini;
  uncertainty.saveToConfigFile(ini, UncertaintyModel::kSection);
  std::vector<std::string> keys;
  ini.getAllKeys(UncertaintyModel::kSection, keys);
  return ConfigWithSettings(base_path, SectionSettings(uncertainty, keys));
}

}  // namespace fp
