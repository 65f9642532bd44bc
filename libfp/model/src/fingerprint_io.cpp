#include "fp/model/fingerprint_io.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/input_file.h"
#include "fp/common/line_reader.h"
#include "fp/common/strict_number.h"

namespace fp {
namespace {

// std::to_chars without a precision gives the shortest text that reads back to the same
// double, which is what makes the codec exact and still readable.
void AppendNumber(std::string& out, double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, r.ptr);
}

void AppendList(std::string& out, const std::vector<Feature>& fs, double Feature::*member) {
  for (std::size_t i = 0; i < fs.size(); ++i) {
    if (i) out.push_back(',');
    AppendNumber(out, fs[i].*member);
  }
}

void AppendNumber(std::string& out, float x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, r.ptr);
}

// One entry per feature, comma-separated; an entry is its components separated by ':', empty
// for a feature without appearance.
void AppendAppearances(std::string& out, const std::vector<Feature>& fs) {
  for (std::size_t i = 0; i < fs.size(); ++i) {
    if (i) out.push_back(',');
    const Appearance& a = fs[i].appearance;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (k) out.push_back(':');
      AppendNumber(out, a[k]);
    }
  }
}

bool NeedsEscape(char c) {
  return static_cast<unsigned char>(c) <= 0x20 || c == '%' || c == '=' || c == 0x7f;
}

std::string Escape(const std::string& s) {
  static const char* kHex = "0123456789ABCDEF";
  std::string out;
  for (char c : s) {
    if (NeedsEscape(c)) {
      const auto b = static_cast<unsigned char>(c);
      out.push_back('%');
      out.push_back(kHex[b >> 4]);
      out.push_back(kHex[b & 15]);
    } else {
      out.push_back(c);
    }
  }
  return out;
}

class LineParser {
 public:
  LineParser(const std::string& file, std::size_t line) : file_(file), line_(line) {}

  [[noreturn]] void Fail(const std::string& reason) const {
    throw ParseError(file_, line_, reason);
  }

  std::string Unescape(std::string_view key, std::string_view s) const {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] != '%') {
        out.push_back(s[i]);
        continue;
      }
      int v = 0;
      if (i + 2 >= s.size() ||
          std::from_chars(s.data() + i + 1, s.data() + i + 3, v, 16).ptr != s.data() + i + 3) {
        Fail("bad %XX escape in '" + std::string(key) + "'");
      }
      // A NUL would end the text wherever it is printed as a C string (fp-match's table).
      if (v == 0) Fail("'" + std::string(key) + "' holds a NUL byte (%00)");
      out.push_back(static_cast<char>(v));
      i += 2;
    }
    return out;
  }

  double Number(std::string_view key, std::string_view text) const {
    double x = 0.0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), x);
    if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size()) {
      Fail("'" + std::string(key) + "': '" + std::string(text) + "' is not a number");
    }
    if (!std::isfinite(x)) Fail("'" + std::string(key) + "': non-finite number");
    return x;
  }

  // A comma list of integers, each read whole as an integer ("1.0" and "1e0" are not).
  std::vector<double> Integers(std::string_view key, std::string_view text) const {
    std::vector<double> out;
    std::size_t start = 0;
    while (!text.empty()) {
      const std::size_t comma = text.find(',', start);
      const std::string_view item = text.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      int v = 0;
      if (ParseStrictNumber(item, v) != NumberStatus::kOk) {
        Fail("'" + std::string(key) + "': '" + std::string(item) + "' is not an integer");
      }
      out.push_back(v);
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return out;
  }

  std::vector<double> List(std::string_view key, std::string_view text) const {
    std::vector<double> out;
    if (text.empty()) return out;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = text.find(',', start);
      out.push_back(
          Number(key, text.substr(start, comma == std::string_view::npos ? std::string_view::npos
                                                                         : comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return out;
  }

  // The `appearance` field: one entry per feature (see AppendAppearances).
  std::vector<Appearance> Appearances(std::string_view text) const {
    std::vector<Appearance> out;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = text.find(',', start);
      const std::string_view entry = text.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      std::vector<float> a;
      std::size_t from = 0;
      while (!entry.empty()) {
        const std::size_t colon = entry.find(':', from);
        if (a.size() == static_cast<std::size_t>(kMaxAppearance)) {
          Fail("'appearance': more than " + std::to_string(kMaxAppearance) +
               " numbers for one feature");
        }
        a.push_back(static_cast<float>(
            Number("appearance",
                   entry.substr(from, colon == std::string_view::npos ? std::string_view::npos
                                                                      : colon - from))));
        if (colon == std::string_view::npos) break;
        from = colon + 1;
      }
      out.emplace_back(std::move(a));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return out;
  }

 private:
  std::string file_;
  std::size_t line_;
};

}  // namespace

std::string FormatFingerprint(const Fingerprint& f) {
  std::string out;
  if (!f.id.empty()) out += "id=" + Escape(f.id) + " ";
  if (!f.label.empty()) out += "label=" + Escape(f.label) + " ";
  if (f.pose) {
    out += "pose=";
    AppendNumber(out, f.pose->x);
    out.push_back(',');
    AppendNumber(out, f.pose->y);
    out.push_back(',');
    AppendNumber(out, f.pose->phi);
    out.push_back(' ');
  }
  out += "symbols=" + f.symbols();
  out += " u=";
  AppendList(out, f.features, &Feature::u);
  out += " bearing=";
  AppendList(out, f.features, &Feature::bearing);
  out += " value=";
  AppendList(out, f.features, &Feature::value);
  // Optional: written only when a feature has an appearance, so that a fingerprint without any is
  // written with the other fields alone.
  const bool any_appearance = std::any_of(f.features.begin(), f.features.end(),
                                          [](const Feature& x) { return !x.appearance.empty(); });
  if (any_appearance) {
    out += " appearance=";
    AppendAppearances(out, f.features);
  }
  // Optional, on the same rule: only when a feature is in a ring other than 0.
  if (HasRings(f)) {
    out += " ring=";
    for (std::size_t i = 0; i < f.features.size(); ++i) {
      if (i) out.push_back(',');
      out += std::to_string(f.features[i].ring);
    }
  }
  return out;
}

Fingerprint ParseFingerprint(std::string_view line, const std::string& file,
                             std::size_t line_number) {
  const LineParser p(file, line_number);
  std::map<std::string, std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size()) break;
    std::size_t end = i;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
    const std::string_view token = line.substr(i, end - i);
    const std::size_t eq = token.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      p.Fail("expected key=value, found '" + std::string(token) + "'");
    }
    const std::string key(token.substr(0, eq));
    static const char* kKeys[] = {"id",      "label", "pose",       "symbols", "u",
                                  "bearing", "value", "appearance", "ring"};
    bool known = false;
    for (const char* k : kKeys) known = known || key == k;
    if (!known) p.Fail("unknown field '" + key + "'");
    if (!fields.emplace(key, token.substr(eq + 1)).second) p.Fail("field '" + key + "' repeated");
    i = end;
  }
  for (const char* required : {"symbols", "u", "bearing"}) {
    if (!fields.count(required)) p.Fail(std::string("missing field '") + required + "'");
  }

  Fingerprint f;
  if (fields.count("id")) f.id = p.Unescape("id", fields["id"]);
  if (fields.count("label")) f.label = p.Unescape("label", fields["label"]);
  if (fields.count("pose")) {
    const auto v = p.List("pose", fields["pose"]);
    if (v.size() != 3) p.Fail("'pose' needs 3 numbers x,y,phi, found " + std::to_string(v.size()));
    f.pose = Pose2D{v[0], v[1], v[2]};
  }
  const std::string_view symbols = fields["symbols"];
  if (symbols.size() > kMaxFingerprintFeatures) {
    p.Fail(std::to_string(symbols.size()) + " features: a fingerprint has at most " +
           std::to_string(kMaxFingerprintFeatures));
  }
  const auto us = p.List("u", fields["u"]);
  const auto bearings = p.List("bearing", fields["bearing"]);
  const auto values = fields.count("value") ? p.List("value", fields["value"])
                                            : std::vector<double>(symbols.size(), 0.0);
  const auto check_count = [&](const char* key, std::size_t n) {
    if (n != symbols.size()) {
      p.Fail(std::string("'") + key + "' has " + std::to_string(n) + " numbers for " +
             std::to_string(symbols.size()) + " symbols");
    }
  };
  check_count("u", us.size());
  check_count("bearing", bearings.size());
  check_count("value", values.size());
  const auto appearances = fields.count("appearance") && !symbols.empty()
                               ? p.Appearances(fields["appearance"])
                               : std::vector<Appearance>(symbols.size());
  check_count("appearance", appearances.size());
  const auto rings = fields.count("ring") ? p.Integers("ring", fields["ring"])
                                          : std::vector<double>(symbols.size(), 0.0);
  check_count("ring", rings.size());

  f.features.reserve(symbols.size());
  for (std::size_t k = 0; k < symbols.size(); ++k) {
    const std::string pos = " (feature " + std::to_string(k + 1) + ")";
    if (!IsValidSymbol(symbols[k])) {
      p.Fail(std::string("symbol '") + symbols[k] + "' is not in the alphabet" + pos);
    }
    if (us[k] < 0.0 || us[k] > 1.0) p.Fail("uncertainty outside [0, 1]" + pos);
    if (bearings[k] < 0.0 || bearings[k] >= 2.0 * M_PI) p.Fail("bearing outside [0, 2π)" + pos);
    if (!(rings[k] >= 0 && rings[k] < kRingCount && rings[k] == std::floor(rings[k]))) {
      p.Fail("ring must be an integer in [0, " + std::to_string(kRingCount - 1) + "]" + pos);
    }
    if (k > 0 && bearings[k] < bearings[k - 1]) p.Fail("bearings not in increasing order" + pos);
    f.features.push_back(Feature{symbols[k], bearings[k], us[k], values[k], appearances[k]});
    f.features.back().ring = static_cast<std::uint8_t>(rings[k]);
  }
  return f;
}

std::vector<Fingerprint> ReadFingerprints(std::istream& in, const std::string& name,
                                          std::vector<std::size_t>* line_numbers) {
  std::vector<Fingerprint> out;
  std::string line;
  ContentLineReader lines(in, name);
  if (line_numbers) line_numbers->clear();
  while (lines.Next(line)) {
    out.push_back(ParseFingerprint(line, name, lines.number()));
    if (line_numbers) line_numbers->push_back(lines.number());
  }
  return out;
}

std::vector<Fingerprint> ReadFingerprintFile(const std::string& path,
                                             std::vector<std::size_t>* line_numbers) {
  RequireRegularFile(path, "fingerprint file");
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open fingerprint file");
  return ReadFingerprints(in, path, line_numbers);
}

std::string FormatFingerprintFile(const std::vector<Fingerprint>& fingerprints) {
  std::string out = "# fingerprints v1: one per line; see README \"Fingerprint files\"\n";
  for (const auto& f : fingerprints) out += FormatFingerprint(f) + "\n";
  return out;
}

void WriteFingerprintFile(const std::string& path, const std::vector<Fingerprint>& fingerprints) {
  WriteFileAtomically(path, FormatFingerprintFile(fingerprints));
}

}  // namespace fp
