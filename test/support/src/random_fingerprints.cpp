#include "fp/test/random_fingerprints.h"

#include <algorithm>
#include <cmath>

namespace fp::test {

std::string AllSymbols() {
  std::string s;
  for (int i = 0; i < kSymbolCount; ++i) s.push_back(SymbolAt(i));
  return s;
}

const std::string kRealisticSymbols = "nnnnnnnnnnnnnnccccccccvvvvvvvfffeeeAABCDEGGHJKLMNPbb";

UncertaintyDraw UniformU(double lo, double hi) {
  return
      [lo, hi](std::mt19937& rng) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
}

UncertaintyDraw FewLevelsU() {
  return
      [](std::mt19937& rng) { return 0.6 + 0.13 * std::uniform_int_distribution<int>(0, 3)(rng); };
}

UncertaintyDraw FloorOrCeilingU() {
  return [](std::mt19937& rng) {
    return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < 0.5 ? 0.6 : 0.99;
  };
}

UncertaintyDraw MostlyClampedU() {
  return [](std::mt19937& rng) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double p = unit(rng);
    return p < 0.3 ? 0.99 : (p < 0.4 ? 0.6 : unit(rng));
  };
}

Fingerprint RandomFingerprint(std::mt19937& rng, const RandomFingerprintSpec& spec) {
  const int n = std::uniform_int_distribution<int>(spec.min_length, spec.max_length)(rng);
  return RandomFingerprintOfLength(rng, n, spec);
}

Fingerprint RandomFingerprintOfLength(std::mt19937& rng, int length,
                                      const RandomFingerprintSpec& spec) {
  std::uniform_int_distribution<std::size_t> pick(0, spec.symbols.size() - 1);
  Fingerprint f;
  for (int i = 0; i < length; ++i) {
    double u = 0.0;
    char symbol = 0;
    if (spec.u_before_symbol) {
      u = spec.u(rng);
      symbol = spec.symbols[pick(rng)];
    } else {
      symbol = spec.symbols[pick(rng)];
      u = spec.u(rng);
    }
    f.features.push_back({symbol, 2 * M_PI * i / std::max(length, 1), u, 0});
  }
  return f;
}

Fingerprint RealisticFingerprint(std::mt19937& rng, int min_length, int max_length, bool coarse_u) {
  return RandomFingerprint(
      rng, {min_length, max_length, kRealisticSymbols, coarse_u ? FloorOrCeilingU() : UniformU()});
}

}  // namespace fp::test
