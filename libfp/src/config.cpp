#include "fp/config.h"

#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/system/filesystem.h>

#include "fp/error.h"

namespace fp {

Config LoadConfig(const std::string& path) {
  Config c;
  if (path.empty()) return c;
  if (!mrpt::system::fileExists(path)) throw Error(path + ": config file not found");
  try {
    mrpt::config::CConfigFile ini(path);
    c.uncertainty.loadFromConfigFile(ini, UncertaintyModel::kSection);
    c.fingerprint.loadFromConfigFile(ini, FingerprintBuilderOptions::kSection);
    c.matching.loadFromConfigFile(ini, CostOptions::kSection);
    c.rawlog.loadFromConfigFile(ini, RawlogOptions::kSection);
    c.laser.loadFromConfigFile(ini, LaserOptions::kSection);
    c.panorama.loadFromConfigFile(ini, PanoramaOptions::kSection);
    c.camera.loadFromConfigFile(ini, VisionOptions::kSection);
    c.extract.loadFromConfigFile(ini, ExtractOptions::kSection);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read config: " + e.what());
  }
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
  std::string out;
  ini.getContent(out);
  return out;
}

}  // namespace fp
