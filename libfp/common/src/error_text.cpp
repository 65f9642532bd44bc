#include "fp/common/error_text.h"

#include <cstdio>

namespace fp {
namespace {

// Length of the valid UTF-8 sequence at s[i] (1 for ASCII), or 0 when it is not one.
std::size_t Utf8Length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  std::size_t n = c < 0x80           ? 1
                  : (c >> 5) == 0x6  ? 2
                  : (c >> 4) == 0xE  ? 3
                  : (c >> 3) == 0x1E ? 4
                                     : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
  }
  return n;
}

}  // namespace

std::string OneLineMessage(std::string_view text, std::size_t max_chars) {
  for (const char* cut : {"\nLocation:", "Location: ", "Call stack backtrace", "\n[ 0]"}) {
    const auto at = text.find(cut);
    if (at != std::string_view::npos) text = text.substr(0, at);
  }
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    const char c = text[i];
    if (c == '\n' || c == '\r' || c == '\t') {
      if (!out.empty() && out.back() != ' ') out.push_back(' ');
      ++i;
      continue;
    }
    const std::size_t n = Utf8Length(text, i);
    const auto b = static_cast<unsigned char>(c);
    if (n == 0 || (n == 1 && (b < 0x20 || b == 0x7f))) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", b);
      out += hex;
      ++i;
      continue;
    }
    out.append(text.substr(i, n));
    i += n;
  }
  for (const char* label : {"==== MRPT exception ==== ", "Message: "}) {
    for (auto at = out.find(label); at != std::string::npos; at = out.find(label)) {
      out.erase(at, std::string(label).size());
    }
  }
  // The labels leave blanks behind them ("0:  Stored"): one blank between words.
  std::string single;
  for (const char c : out) {
    if (c != ' ' || single.empty() || single.back() != ' ') single.push_back(c);
  }
  while (!single.empty() && single.back() == ' ') single.pop_back();
  return single;
}

}  // namespace fp
