// A noisy copy of a fingerprint, as a revisit of its place sees it: for the matching tests.
#pragma once

#include <random>
#include <string>

#include "fp/model/fingerprint.h"
#include "fp/test/random_fingerprints.h"

namespace fp::test {

/// How a noisy copy differs from its original.
struct NoisyCopySpec {
  std::string symbols = kRealisticSymbols;  ///< what a misread symbol is drawn from (uniformly)
  /// When > 0, each kept feature's u moves by u_jitter·(x − 0.5), x uniform in [0, 1), clamped
  /// to [0, 1]; when 0 nothing is drawn for u.
  double u_jitter = 0.0;
};

/// f cyclically rotated by a random shift (rng() % size: the heading is unknown), then each
/// feature missed with probability 0.1 or misread (its symbol redrawn) with probability 0.1, and
/// its u jittered if the spec says so. The copy has no id, label or pose.
Fingerprint NoisyCopy(std::mt19937& rng, const Fingerprint& f, const NoisyCopySpec& spec = {});

}  // namespace fp::test
