// What an INI config may contain: exactly the sections and keys its defaults save. Both config
// loaders (config.h for the tools, sensor_rig.h for fp-simulate) read their file through
// ReadConfigFile, which checks it against that first, so that a misspelt section or key is an
// error naming the file rather than a setting silently left at its default.
#pragma once

#include <mrpt/config/CConfigFileBase.h>

#include <functional>
#include <string>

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

}  // namespace fp
