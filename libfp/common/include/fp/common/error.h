// The one exception type of libfp. Every error that reaches a user names the file (or the
// argument) and what is wrong with it, so that the apps can print it as is and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace fp {

class Error : public std::runtime_error {
 public:
  /// A NUL byte in `what` (quoted from a binary input) is kept as the four characters "\x00":
  /// what() is a C string, which would end at the NUL and lose the rest of the message.
  explicit Error(const std::string& what) : std::runtime_error(WithoutNul(what)) {}
  explicit Error(const char* what) : std::runtime_error(what) {}

 private:
  static std::string WithoutNul(const std::string& s) {
    if (s.find('\0') == std::string::npos) return s;
    std::string out;
    for (const char c : s) {
      if (c == '\0') {
        out += "\\x00";
      } else {
        out.push_back(c);
      }
    }
    return out;
  }
};

/// "file:line: reason" — the form compilers use, which editors can jump to.
inline Error ParseError(const std::string& file, std::size_t line, const std::string& reason) {
  return Error(file + ":" + std::to_string(line) + ": " + reason);
}

}  // namespace fp
