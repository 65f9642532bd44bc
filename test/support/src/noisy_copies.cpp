#include "fp/test/noisy_copies.h"

#include <algorithm>

namespace fp::test {

Fingerprint NoisyCopy(std::mt19937& rng, const Fingerprint& f, const NoisyCopySpec& spec) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, spec.symbols.size() - 1);
  Fingerprint q;
  const int n = static_cast<int>(f.size());
  const int shift = n ? static_cast<int>(rng() % n) : 0;
  for (int j = 0; j < n; ++j) {
    Feature x = f.features[(j + shift) % n];
    const double p = unit(rng);
    if (p < 0.1) continue;                            // occluded
    if (p < 0.2) x.symbol = spec.symbols[pick(rng)];  // misread
    if (spec.u_jitter > 0) {
      x.u = std::min(1.0, std::max(0.0, x.u + spec.u_jitter * (unit(rng) - 0.5)));
    }
    q.features.push_back(x);
  }
  return q;
}

}  // namespace fp::test
