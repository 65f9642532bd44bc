// Fingerprints drawn like extracted ones (docs/design.md "Features and fingerprints"), for the
// benchmarks of matching against a map and of topo-slam at scale (test/benchmark). The
// repository holds no extracted dataset yet; the distribution follows snapshots of the extraction
// work on this machine (laser-only CARMEN logs: ~20 features, 'n' 72–84 %, 'e' 13–28 %, 'c' 3–7 %;
// panoramas: ~28 features, 'v' 41 %, 'n' 39 %, hues 20 % led by 'B'/'C'), combined for a robot with
// both sensors:
//   length       normal(40, 9) clamped to [16, 64] (typical 20–60);
//   symbols      'n' 42 % (and a following 'n' with probability 0.4: runs of empty space),
//                'v' 18 %, 'e' 12 %, 'c' 8 %, 'f' 3 %, 'b' 2 % (rare), hues 15 % (led by
//                'B', 'C', 'K', 'J');
//   u            'n' 85 % at 0.99, else uniform in [0.22, 0.99] (short gaps); others 40 % at
//                the model's ceiling 0.99, 10 % at its floor 0.6, else uniform in between;
//                'b' fixed at 0.99.
// Maps are built like a robot's (MapLikeFingerprints): places of 10 consecutive nodes, each
// node an observation of the previous one (10 % of features dropped, 5 % misread, 5 % inserted,
// u jittered), so neighbouring nodes look alike as they do along a corridor.
#pragma once

#include <random>
#include <vector>

#include "fp/model/fingerprint.h"

namespace fp::test {

/// One symbol from the pool above.
char DrawExtractedLikeSymbol(std::mt19937& rng);
/// One feature's u, as above.
double DrawExtractedLikeU(std::mt19937& rng, char symbol);
/// One fingerprint, as above (bearings evenly spaced).
Fingerprint DrawExtractedLikeFingerprint(std::mt19937& rng);
/// A fresh observation of `f`: 10 % of features dropped, 5 % misread, 5 % inserted, u jittered;
/// cyclically rotated by a random shift when `rotate`.
Fingerprint ObserveExtractedLike(std::mt19937& rng, const Fingerprint& f, bool rotate);
/// `nodes` fingerprints as a robot makes them: places of 10 consecutive nodes, each node an
/// observation of the previous one (`places` false: independent random nodes).
std::vector<Fingerprint> MapLikeFingerprints(std::mt19937& rng, int nodes, bool places);

}  // namespace fp::test
