// The cost model's appearance term (cost_model.h): added only between two features of one
// symbol that both have an appearance, linear in their distance up to appearance_scale.
#include "fp/matching/cost_model.h"

#include <gtest/gtest.h>

#include "fp/common/error.h"

namespace fp {
namespace {

Feature WithAppearance(char symbol, std::initializer_list<float> values) {
  Feature f;
  f.symbol = symbol;
  f.appearance = Appearance(std::vector<float>(values));
  return f;
}

TEST(CostModel, AppearanceAddsToOneSymbolsCostOnly) {
  CostOptions o;
  o.appearance_cost = 0.5;
  o.appearance_scale = 10.0;
  const CostModel costs(o);
  const Feature a = WithAppearance('v', {0, 0, 0});
  // Distance 5 of 10: half the appearance cost.
  EXPECT_DOUBLE_EQ(costs.FeatureSubstitution(a, WithAppearance('v', {3, 4, 0})), 0.25);
  // Beyond the scale the term saturates.
  EXPECT_DOUBLE_EQ(costs.FeatureSubstitution(a, WithAppearance('v', {30, 40, 0})), 0.5);
  // Different symbols, a missing appearance, or sizes that differ: the symbols' cost alone.
  const Feature hue = WithAppearance('A', {30, 40, 0});
  EXPECT_EQ(costs.FeatureSubstitution(a, hue), costs.Substitution('v', 'A'));
  Feature bare;
  bare.symbol = 'v';
  EXPECT_EQ(costs.FeatureSubstitution(a, bare), 0.0);
  EXPECT_EQ(costs.FeatureSubstitution(a, WithAppearance('v', {9, 9})), 0.0);
  // With uncertainty the whole cost is weighted by the mean u.
  Feature b = WithAppearance('v', {3, 4, 0});
  Feature c = a;
  b.u = 0.5;
  c.u = 1.0;
  EXPECT_DOUBLE_EQ(costs.SubstitutionWithUncertainty(c, b), 0.25 * 0.75);
  EXPECT_TRUE(costs.uses_appearance());
}

TEST(CostModel, AppearanceOffIsTheSymbolsCost) {
  CostOptions o;
  o.appearance_cost = 0.0;
  const CostModel costs(o);
  EXPECT_FALSE(costs.uses_appearance());
  EXPECT_EQ(costs.FeatureSubstitution(WithAppearance('v', {0}), WithAppearance('v', {100})), 0.0);
}

TEST(CostModel, InvalidAppearanceOptionsAreNamed) {
  CostOptions o;
  o.appearance_scale = 0.0;
  EXPECT_THROW(
      {
        try {
          CostModel{o};
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("appearance_scale"), std::string::npos);
          throw;
        }
      },
      Error);
}

// [matching] colour_weight is a weight of the recommended recogniser (recommended_recogniser.h):
// in [0, 1], both ends included; outside, an error naming it.
TEST(CostModel, TheColourWeightIsAWeight) {
  CostOptions o;
  for (const double w : {0.0, 0.45, 1.0}) {
    o.colour_weight = w;
    EXPECT_NO_THROW(o.Validate()) << w;
  }
  for (const double w : {-0.1, 1.5}) {
    o.colour_weight = w;
    try {
      o.Validate();
      ADD_FAILURE() << w;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("colour_weight"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fp
