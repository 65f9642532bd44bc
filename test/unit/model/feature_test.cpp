#include "fp/model/feature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fp {
namespace {

TEST(Feature, AlphabetIndexRoundTrips) {
  int valid = 0;
  for (int c = 0; c < 256; ++c) {
    const char s = static_cast<char>(c);
    if (!IsValidSymbol(s)) continue;
    ++valid;
    EXPECT_EQ(SymbolAt(SymbolIndex(s)), s);
  }
  EXPECT_EQ(valid, kSymbolCount);
  EXPECT_FALSE(IsValidSymbol('a'));
  EXPECT_FALSE(IsValidSymbol('Q'));
}

TEST(Feature, TypesAndModalities) {
  EXPECT_EQ(TypeOf('v'), FeatureType::kVerticalEdge);
  EXPECT_EQ(TypeOf('G'), FeatureType::kHue);
  EXPECT_EQ(TypeOf('c'), FeatureType::kCorner);
  EXPECT_EQ(TypeOf('e'), FeatureType::kSegmentEnd);
  EXPECT_EQ(TypeOf('b'), FeatureType::kBeacon);
  EXPECT_EQ(TypeOf('f'), FeatureType::kVirtual);
  EXPECT_EQ(TypeOf('n'), FeatureType::kEmptySpace);
  EXPECT_EQ(ModalityOf('A'), Modality::kCamera);
  EXPECT_EQ(ModalityOf('b'), Modality::kLaser);
  EXPECT_EQ(ModalityOf('f'), Modality::kFused);
  EXPECT_EQ(ModalityOf('n'), Modality::kEmptySpace);
  EXPECT_EQ(*HueBin('P'), 15);
  EXPECT_FALSE(HueBin('c').has_value());
  EXPECT_EQ(HueSymbol(17), 'B');
  EXPECT_EQ(HueSymbol(-1), 'P');
}

TEST(Feature, BearingsWrap) {
  EXPECT_DOUBLE_EQ(WrapBearing(-M_PI / 2), 1.5 * M_PI);
  EXPECT_DOUBLE_EQ(WrapBearing(5 * M_PI), M_PI);
  EXPECT_LT(WrapBearing(-1e-18), 2 * M_PI);
  EXPECT_NEAR(AngularDistance(0.1, 2 * M_PI - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(AngularDistance(0.0, M_PI), M_PI, 1e-12);
}

TEST(Appearance, CopiesAreDeepAndNoValuesIsNone) {
  EXPECT_TRUE(Appearance(std::vector<float>{}).empty());
  EXPECT_EQ(Appearance(), Appearance(std::vector<float>{}));
  Appearance a(std::vector<float>{1.0f, -2.5f});
  const Appearance b = a;
  Appearance c;
  c = b;
  a = Appearance(std::vector<float>{3.0f});  // changes a, not its copies
  EXPECT_EQ(b.values(), (std::vector<float>{1.0f, -2.5f}));
  EXPECT_EQ(c, b);
  EXPECT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], 3.0f);
  EXPECT_NE(a, b);
  EXPECT_EQ(*AppearanceDistance(b, c), 0.0);
  EXPECT_FALSE(AppearanceDistance(a, b).has_value());  // sizes differ
  EXPECT_TRUE(Appearance().values().empty());
}

// A map holds tens of features per node (issue 19's bytes per node): the appearance, which
// laser features never have, is one pointer in each.
TEST(Feature, WithoutAppearanceTakesFourWordsAndTheSymbol) {
  EXPECT_EQ(sizeof(Appearance), sizeof(void*));
  EXPECT_LE(sizeof(Feature), 3 * sizeof(double) + sizeof(void*) + alignof(double));
}

}  // namespace
}  // namespace fp
