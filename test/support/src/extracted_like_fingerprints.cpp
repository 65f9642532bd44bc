#include "fp/test/extracted_like_fingerprints.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fp::test {

char DrawExtractedLikeSymbol(std::mt19937& rng) {
  static const std::string kPool = [] {
    std::string p;
    p += std::string(42, 'n') + std::string(18, 'v') + std::string(12, 'e') + std::string(8, 'c') +
         std::string(3, 'f') + std::string(2, 'b');
    p += "BBBBBCCCCKKJJAD";  // 15 % hues
    return p;
  }();
  return kPool[std::uniform_int_distribution<std::size_t>(0, kPool.size() - 1)(rng)];
}

double DrawExtractedLikeU(std::mt19937& rng, char symbol) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (symbol == 'b') return 0.99;
  const double p = unit(rng);
  if (symbol == 'n') return p < 0.85 ? 0.99 : 0.22 + 0.77 * unit(rng);
  if (p < 0.4) return 0.99;
  if (p < 0.5) return 0.6;
  return 0.6 + 0.39 * unit(rng);
}

Fingerprint DrawExtractedLikeFingerprint(std::mt19937& rng) {
  std::normal_distribution<double> len(40.0, 9.0);
  const int n = std::clamp(static_cast<int>(std::lround(len(rng))), 16, 64);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Fingerprint f;
  while (static_cast<int>(f.size()) < n) {
    char s = DrawExtractedLikeSymbol(rng);
    if (!f.empty() && f.features.back().symbol == 'n' && unit(rng) < 0.4) s = 'n';
    f.features.push_back({s, 0.0, DrawExtractedLikeU(rng, s), 0.0});
  }
  for (std::size_t i = 0; i < f.size(); ++i) f.features[i].bearing = 2 * M_PI * i / f.size();
  return f;
}

Fingerprint ObserveExtractedLike(std::mt19937& rng, const Fingerprint& f, bool rotate) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Fingerprint q;
  const std::size_t n = f.size();
  const std::size_t shift = rotate && n ? rng() % n : 0;
  for (std::size_t j = 0; j < n; ++j) {
    Feature x = f.features[(j + shift) % n];
    const double p = unit(rng);
    if (p < 0.10) continue;
    if (p < 0.15) x.symbol = DrawExtractedLikeSymbol(rng);
    x.u = std::clamp(x.u + 0.1 * (unit(rng) - 0.5), 0.22, 0.99);
    q.features.push_back(x);
    if (unit(rng) < 0.05) {
      const char s = DrawExtractedLikeSymbol(rng);
      q.features.push_back({s, 0.0, DrawExtractedLikeU(rng, s), 0.0});
    }
  }
  for (std::size_t i = 0; i < q.size(); ++i) q.features[i].bearing = 2 * M_PI * i / q.size();
  return q;
}

std::vector<Fingerprint> MapLikeFingerprints(std::mt19937& rng, int nodes, bool places) {
  std::vector<Fingerprint> map;
  while (static_cast<int>(map.size()) < nodes) {
    map.push_back(DrawExtractedLikeFingerprint(rng));
    for (int t = 1; places && t < 10 && static_cast<int>(map.size()) < nodes; ++t) {
      map.push_back(ObserveExtractedLike(rng, map.back(), false));
    }
  }
  return map;
}

}  // namespace fp::test
