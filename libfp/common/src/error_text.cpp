#include "fp/common/error_text.h"

#include <algorithm>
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

// `n` bytes from the start (or, `from_end`, the end) of `s`, moved off the middle of a UTF-8
// sequence so that no character is cut.
std::string_view Part(std::string_view s, std::size_t n, bool from_end) {
  if (n >= s.size()) return s;
  const auto continuation = [&](std::size_t i) {
    return i < s.size() && (static_cast<unsigned char>(s[i]) >> 6) == 0x2;
  };
  if (from_end) {
    std::size_t at = s.size() - n;
    while (continuation(at)) ++at;
    return s.substr(at);
  }
  while (n > 0 && continuation(n)) --n;
  return s.substr(0, n);
}

// Each word (a run without blanks: a path, a quoted value) longer than `word_max` keeps its
// start and its end; then, if the whole is still longer than `max_chars`, its start and end.
// The message's own words, around what it quotes, survive: a long value echoed no longer
// pushes the problem out of the line.
std::string Shorten(const std::string& text, std::size_t max_chars) {
  const std::size_t word_max = std::max<std::size_t>(24, max_chars / 3);
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t end = std::min(text.find(' ', i), text.size());
    const std::string_view word = std::string_view(text).substr(i, end - i);
    if (word.size() > word_max) {
      out.append(Part(word, word_max * 2 / 3, false));
      out += "...";
      out.append(Part(word, word_max / 3, true));
    } else {
      out.append(word);
    }
    if (end < text.size()) out.push_back(' ');
    i = end + 1;
  }
  if (out.size() <= max_chars) return out;
  const std::string_view all(out);
  return std::string(Part(all, max_chars / 3, false)) + " ... " +
         std::string(Part(all, max_chars - max_chars / 3, true));
}

}  // namespace

std::string OneLineMessage(std::string_view text, std::size_t max_chars) {
  for (const char* cut : {"\nLocation:", "Location: ", "Call stack backtrace", "\n[ 0]"}) {
    const auto at = text.find(cut);
    if (at != std::string_view::npos) text = text.substr(0, at);
  }
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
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
  return Shorten(single, max_chars);
}

}  // namespace fp
