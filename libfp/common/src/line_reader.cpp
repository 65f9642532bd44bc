#include "fp/common/line_reader.h"

#include "fp/common/error.h"

namespace fp {

bool ContentLineReader::Next(std::string& line) {
  while (std::getline(in_, line)) {
    ++number_;
    // No text format holds a NUL: a field would end at it wherever it is printed as a C string.
    if (line.find('\0') != std::string::npos) {
      throw ParseError(name_, number_, "a NUL byte in the line (binary content?)");
    }
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '#') return true;
  }
  if (in_.bad()) throw Error(name_ + ": read error after line " + std::to_string(number_));
  return false;
}

}  // namespace fp
