// Writing numbers into MRPT INI configs exactly: CConfigFileBase::write(double) keeps a few
// significant digits, so a saved and reloaded config would differ from the one in memory. The
// option tables (option_table.h) save every real with this.
#pragma once

#include <charconv>
#include <string>

namespace fp {

/// The shortest text that reads back to the same double.
inline std::string ExactDoubleText(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), value);
  return std::string(buf, r.ptr);
}

}  // namespace fp
