#include "fp/model/feature.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace fp
