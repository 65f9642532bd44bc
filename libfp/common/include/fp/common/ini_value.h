// Writing numbers into MRPT INI configs exactly: CConfigFileBase::write(double) keeps a few
// significant digits, so a saved and reloaded config would differ from the one in memory.
#pragma once

#include <mrpt/config/CConfigFileBase.h>

#include <charconv>
#include <string>

namespace fp {

/// The shortest text that reads back to the same double.
inline std::string ExactDoubleText(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, r.ptr);
}

/// Writes `value` in the shortest text that reads back to the same double.
inline void WriteExactDouble(mrpt::config::CConfigFileBase& c, const std::string& section,
                             const std::string& key, double value) {
  c.write(section, key, ExactDoubleText(value));
}

}  // namespace fp
