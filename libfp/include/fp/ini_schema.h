// What an INI config may contain: exactly the sections and keys its defaults save. Both config
// loaders (config.h for the tools, sensor_rig.h for fp-simulate) check a file against that
// before reading it, so that a misspelt section or key is an error naming the file rather
// than a setting silently left at its default.
#pragma once

#include <mrpt/config/CConfigFileBase.h>

#include <string>

namespace fp {

/// Throws fp::Error "PATH: unknown section [S]" or "PATH: [S] has no key 'K' (a typo?)" when
/// `ini` holds a section or key that `defaults` (the INI text the default options save) lacks.
void CheckKnownKeys(const mrpt::config::CConfigFileBase& ini, const std::string& defaults,
                    const std::string& path);

}  // namespace fp
