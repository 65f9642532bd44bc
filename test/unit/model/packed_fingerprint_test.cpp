// PackedFingerprint: a map's nodes hold their fingerprints packed, so unpacking must give back
// exactly what was packed (the map's matching and updates read it), in less memory than the
// objects.
#include "fp/model/packed_fingerprint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

namespace fp {
namespace {

Fingerprint Drawn(std::mt19937& rng, int features, bool appearance) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::string alphabet = "vABCPcebfn";
  Fingerprint f;
  for (int i = 0; i < features; ++i) {
    Feature x(alphabet[static_cast<std::size_t>(i) % alphabet.size()], 2 * M_PI * unit(rng),
              unit(rng), 10 * unit(rng));
    if (appearance && i % 3 == 0) {
      x.appearance = Appearance({static_cast<float>(unit(rng)), static_cast<float>(unit(rng))});
    }
    f.features.push_back(std::move(x));
  }
  return f;
}

TEST(PackedFingerprint, UnpacksToWhatWasPackedBitForBit) {
  std::mt19937 rng(5);
  Fingerprint full = Drawn(rng, 37, true);
  full.id = "node_12";
  full.label = "kitchen";
  full.pose = Pose2D{1.0 / 3.0, -2.5, 3.0};
  full.features[4].u = std::nextafter(0.99, 1.0);  // every bit of a double, not a rounding
  full.features[5].value = std::numeric_limits<double>::denorm_min();
  for (const Fingerprint& f : {full, Drawn(rng, 20, false), Fingerprint()}) {
    const PackedFingerprint packed(f);
    EXPECT_EQ(packed.Unpack(), f) << f.symbols();
    EXPECT_EQ(packed.size(), f.size());
    EXPECT_EQ(PackedFingerprint(packed.Unpack()), packed);
  }
  EXPECT_EQ(PackedFingerprint().Unpack(), Fingerprint());
  PackedFingerprint from(full);
  const PackedFingerprint to(std::move(from));
  EXPECT_EQ(to.Unpack(), full);
  EXPECT_NE(PackedFingerprint(full), PackedFingerprint(Drawn(rng, 37, true)));
}

// What it is for: a 30-feature laser-and-camera node without appearance takes about 25 bytes a
// feature packed, against 40 a feature plus the Fingerprint object as objects.
TEST(PackedFingerprint, HoldsAFeatureInItsSymbolAndThreeDoubles) {
  std::mt19937 rng(6);
  Fingerprint f = Drawn(rng, 30, false);
  f.id = "node_123";
  const PackedFingerprint packed(f);
  EXPECT_LE(packed.heap_bytes(), 30 * (1 + 3 * sizeof(double)) + 40);
  EXPECT_LT(sizeof(packed) + packed.heap_bytes(),
            (sizeof(f) + f.features.size() * sizeof(Feature)) * 2 / 3);
}

}  // namespace
}  // namespace fp
