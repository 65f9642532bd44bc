// Random fingerprints for the matching tests and benchmarks. A fingerprint of n features has
// evenly spaced bearings (2π·i/n) and value 0; its length, symbols and uncertainties come from
// the generator in a fixed order (the length, then per feature its u and its symbol, in the
// order the spec says), so that a seed always gives the same fingerprints.
#pragma once

#include <functional>
#include <random>
#include <string>

#include "fp/model/fingerprint.h"

namespace fp::test {

/// Every symbol of the alphabet once, in the alphabet's order.
std::string AllSymbols();

/// A pool with about the symbol frequencies of extracted fingerprints: mostly empty space,
/// corners and edges, fewer hues, rare beacons.
extern const std::string kRealisticSymbols;

/// Draws the uncertainty of one feature.
using UncertaintyDraw = std::function<double(std::mt19937&)>;

/// Uniform in [lo, hi).
UncertaintyDraw UniformU(double lo = 0.0, double hi = 1.0);
/// A few levels, 0.6 + 0.13·k with k uniform in 0..3, as the uncertainty model's clamps produce:
/// exact ties between rotations are common (a fine u makes near-ties common).
UncertaintyDraw FewLevelsU();
/// The model's floor 0.6 or its ceiling 0.99, with even odds.
UncertaintyDraw FloorOrCeilingU();
/// 0.99 with probability 0.3, 0.6 with probability 0.1, else uniform in [0, 1).
UncertaintyDraw MostlyClampedU();

/// How random fingerprints are drawn.
struct RandomFingerprintSpec {
  int min_length = 0;  ///< the length is uniform in [min_length, max_length]
  int max_length = 40;
  std::string symbols = AllSymbols();  ///< each symbol uniform over this pool
  UncertaintyDraw u = UniformU();
  bool u_before_symbol = true;  ///< per feature, u is drawn before the symbol (else after it)
};

/// A fingerprint of random length.
Fingerprint RandomFingerprint(std::mt19937& rng, const RandomFingerprintSpec& spec);

/// A fingerprint of `length` features (no length is drawn; the spec's lengths are unused).
Fingerprint RandomFingerprintOfLength(std::mt19937& rng, int length,
                                      const RandomFingerprintSpec& spec);

/// Realistic symbols, u at the model's floor or ceiling when coarse (exact ties between
/// fingerprints are common) or else uniform, u drawn first: the map matcher tests' fingerprints.
Fingerprint RealisticFingerprint(std::mt19937& rng, int min_length, int max_length, bool coarse_u);

}  // namespace fp::test
