#include "fp/model/fingerprint.h"

#include <algorithm>
#include <cmath>

#include "fp/common/error.h"

namespace fp {

std::string Fingerprint::symbols() const {
  std::string s;
  s.reserve(features.size());
  for (const auto& f : features) s.push_back(f.symbol);
  return s;
}

bool HasRings(const Fingerprint& f) {
  return std::any_of(f.features.begin(), f.features.end(),
                     [](const Feature& x) { return x.ring != 0; });
}

Fingerprint FingerprintFromSymbols(const std::string& symbols, double u) {
  Fingerprint fp;
  const double step = symbols.empty() ? 0.0 : 2.0 * M_PI / static_cast<double>(symbols.size());
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    if (!IsValidSymbol(symbols[i])) {
      throw Error(std::string("symbol '") + symbols[i] + "' is not in the fingerprint alphabet");
    }
    fp.features.push_back(Feature{symbols[i], step * static_cast<double>(i), u, 0.0, {}});
  }
  return fp;
}

}  // namespace fp
