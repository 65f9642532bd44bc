#include "fp/pipeline/config.h"

#include <mrpt/config/CConfigFileMemory.h>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/ini_schema.h"

namespace fp {

Config LoadConfig(const std::string& path) {
  Config c;
  if (path.empty()) return c;
  ReadConfigFile(path, FormatConfig(Config()),
                 [&c](const mrpt::config::CConfigFileBase& ini) { LoadSections(ini, c); });
  return c;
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

std::string WithUncertainty(const std::string& base_path, const UncertaintyModel& uncertainty) {
  mrpt::config::CConfigFileMemory ini;
  ini.setContent(base_path.empty() ? FormatConfig(Config()) : ReadWholeFile(base_path));
  uncertainty.saveToConfigFile(ini, UncertaintyModel::kSection);
  std::string content;
  ini.getContent(content);
  return content;
}

}  // namespace fp
