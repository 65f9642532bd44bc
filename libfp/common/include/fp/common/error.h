// The one exception type of libfp. Every error that reaches a user names the file (or the
// argument) and what is wrong with it, so that the apps can print it as is and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace fp {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line: reason" — the form compilers use, which editors can jump to.
inline Error ParseError(const std::string& file, std::size_t line, const std::string& reason) {
  return Error(file + ":" + std::to_string(line) + ": " + reason);
}

}  // namespace fp
