// What an INI config may contain: exactly the sections and keys its defaults save. Both config
// loaders (config.h for the tools, sensor_rig.h for fp-simulate) read their file through
// ReadConfigFile, which checks it against that first, so that a misspelt section or key is an
// error naming the file rather than a setting silently left at its default.
#pragma once

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <functional>
#include <string>
#include <type_traits>

namespace fp {

/// Throws fp::Error "PATH: unknown section [S]" or "PATH: [S] has no key 'K' (a typo?)" when
/// `ini` holds a section or key that `defaults` (the INI text the default options save) lacks.
void CheckKnownKeys(const mrpt::config::CConfigFileBase& ini, const std::string& defaults,
                    const std::string& path);

/// Opens the INI file `path`, checks it against `defaults` (CheckKnownKeys) and calls `load`
/// on it. Every error is one fp::Error naming the file: "PATH: config file not found", the
/// key checks, an invalid value as the options' Validate() says it, or "PATH: cannot read
/// config: ...".
void ReadConfigFile(const std::string& path, const std::string& defaults,
                    const std::function<void(const mrpt::config::CConfigFileBase&)>& load);

/// A configuration made of options structs, one INI section each, lists its sections once:
/// `Config::VisitSections(config, visit)` calls visit(options) for each of its structs, in file
/// order, and each struct names its section (kSection). These two are load and save over it.
template <class Config>
void LoadSections(const mrpt::config::CConfigFileBase& ini, Config& config) {
  Config::VisitSections(config, [&ini](auto& options) {
    options.loadFromConfigFile(ini, std::decay_t<decltype(options)>::kSection);
  });
}
template <class Config>
std::string FormatSections(const Config& config) {
  mrpt::config::CConfigFileMemory ini;
  Config::VisitSections(config, [&ini](const auto& options) {
    options.saveToConfigFile(ini, std::decay_t<decltype(options)>::kSection);
  });
  std::string out;
  ini.getContent(out);
  return out;
}

}  // namespace fp
