#include "fp/common/ini_schema.h"

#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/system/filesystem.h>

#include <algorithm>
#include <vector>

#include "fp/common/error.h"

namespace fp {

void CheckKnownKeys(const mrpt::config::CConfigFileBase& ini, const std::string& defaults,
                    const std::string& path) {
  mrpt::config::CConfigFileMemory known;
  known.setContent(defaults);
  std::vector<std::string> sections;
  ini.getAllSections(sections);
  for (const std::string& section : sections) {
    if (section.empty()) continue;
    if (!known.sectionExists(section)) {
      throw Error(path + ": unknown section [" + section + "]");
    }
    std::vector<std::string> keys, known_keys;
    ini.getAllKeys(section, keys);
    known.getAllKeys(section, known_keys);
    for (const std::string& key : keys) {
      if (std::find(known_keys.begin(), known_keys.end(), key) == known_keys.end()) {
        throw Error(path + ": [" + section + "] has no key '" + key + "' (a typo?)");
      }
    }
  }
}

void ReadConfigFile(const std::string& path, const std::string& defaults,
                    const std::function<void(const mrpt::config::CConfigFileBase&)>& load) {
  if (!mrpt::system::fileExists(path)) throw Error(path + ": config file not found");
  try {
    mrpt::config::CConfigFile ini(path);
    CheckKnownKeys(ini, defaults, path);
    load(ini);
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) throw;  // already names the file
    throw Error(path + ": " + what);
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read config: " + e.what());
  }
}

}  // namespace fp
