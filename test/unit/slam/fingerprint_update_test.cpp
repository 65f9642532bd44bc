#include "fp/slam/fingerprint_update.h"

#include <gtest/gtest.h>

#include <string>

#include "fp/matching/global_alignment.h"

namespace fp {
namespace {

TEST(FingerprintUpdate, ReobservedAveragedUnseenDecreasedAndDeletedNewAdded) {
  Fingerprint map_fp = FingerprintFromSymbols("cvAb", 0.9);
  map_fp.features[1].u = 0.35;  // 'v': one unseen pass from deletion (min_u 0.3, step 0.1)
  Fingerprint obs = FingerprintFromSymbols("cAbG", 0.5);
  const GlobalAlignment ga(CostModel(), true);
  const MatchResult m = ga.Match(map_fp, obs);
  MapUpdateOptions o;
  FingerprintUpdateStats st;
  const Fingerprint out = UpdateFingerprint(map_fp, obs, m, o, &st);
  EXPECT_EQ(st.deleted, 1);
  EXPECT_GE(st.reobserved, 3);
  EXPECT_EQ(out.symbols().find('v'), std::string::npos);
  for (const Feature& f : out.features) {
    if (f.symbol == 'c') {
      EXPECT_DOUBLE_EQ(f.u, 0.7);  // (0.9 + 0.5) / 2
    }
  }
  EXPECT_NE(out.symbols().find('G'), std::string::npos);  // the new feature is added
}

}  // namespace
}  // namespace fp
