// The colour weight fit (fp/calibration/colour_weight_fit.h) on small cost matrices whose answer is
// known: colour that separates two places the order confuses gets a weight, colour that misleads
// gets none, the expected first-per-label share is the mean of its products, a query is never its
// own reference, and the kept weight is the middle of the best plateau.
#include "fp/calibration/colour_weight_fit.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fp/common/error.h"

namespace fp {
namespace {

using Matrix = std::vector<std::vector<double>>;

// Two places of three photos (A: 0-2, B: 3-5) and two distractors (6, 7): `own` between photos
// of one place, `other` between A and B, `distractor` to and from the distractors; the diagonal
// (a photo against itself) is 0, as a matcher gives it, and must never count.
Matrix Blocks(double own, double other, double distractor) {
  const std::vector<int> place = {0, 0, 0, 1, 1, 1, 2, 3};
  Matrix m(place.size(), std::vector<double>(place.size()));
  for (std::size_t q = 0; q < place.size(); ++q) {
    for (std::size_t r = 0; r < place.size(); ++r) {
      m[q][r] = q == r                           ? 0.0
                : place[q] >= 2 || place[r] >= 2 ? distractor
                : place[q] == place[r]           ? own
                                                 : other;
    }
  }
  return m;
}

const std::vector<std::string> kBlockLabels = {"a", "a", "a", "b", "b", "b", "c", "d"};

TEST(ColourWeightFit, ColourThatSeparatesWhatTheOrderConfusesGetsAWeight) {
  // The order prefers the other place (0.9 against 1.0); colour says which is which (0.1 against
  // 1.0). Each term is divided by its median (1.0 for both), so the fused cost of the own place is
  // (1 − w) + 0.1 w and of the other 0.9 (1 − w) + w: below it for every w above 0.1.
  const ColourWeightFit fit =
      FitColourWeight(Blocks(1.0, 0.9, 2.0), Blocks(0.1, 1.0, 1.0), kBlockLabels);
  EXPECT_EQ(fit.photos, 8u);
  EXPECT_EQ(fit.places, 4u);
  EXPECT_EQ(fit.queries, 6u) << "the distractors are references only";
  ASSERT_EQ(fit.candidates.size(), 21u);
  EXPECT_DOUBLE_EQ(fit.candidates[0].first_per_label, 0.0);
  EXPECT_DOUBLE_EQ(fit.candidates[0].leave_one_out, 0.0);
  EXPECT_DOUBLE_EQ(fit.candidates[2].first_per_label, 0.0) << "w = 0.1 ties, which is no win";
  for (std::size_t i = 3; i < fit.candidates.size(); ++i) {
    EXPECT_DOUBLE_EQ(fit.candidates[i].first_per_label, 1.0) << fit.candidates[i].weight;
    EXPECT_DOUBLE_EQ(fit.candidates[i].leave_one_out, 1.0) << fit.candidates[i].weight;
  }
  // The plateau 0.15 … 1: its middle.
  EXPECT_DOUBLE_EQ(fit.weight(), 0.55);
  EXPECT_EQ(fit.cross_validated_queries, 6u);
  EXPECT_DOUBLE_EQ(fit.cross_validated_first_per_label, 1.0);
  EXPECT_DOUBLE_EQ(fit.cross_validated_leave_one_out, 1.0);
  EXPECT_GT(fit.cross_validated_weight_min, 0.1);
}

TEST(ColourWeightFit, ColourThatMisleadsGetsNone) {
  // The order is right by a hair (0.99 against 1.0), colour wrong (1.0 against 0.1): any colour
  // at all tips the other place ahead. The diagonal is 0: were a photo its own reference, every
  // query would be recognised at every weight.
  const ColourWeightFit fit =
      FitColourWeight(Blocks(0.99, 1.0, 2.0), Blocks(1.0, 0.1, 1.0), kBlockLabels);
  EXPECT_DOUBLE_EQ(fit.weight(), 0.0);
  EXPECT_DOUBLE_EQ(fit.candidates[0].first_per_label, 1.0);
  EXPECT_DOUBLE_EQ(fit.candidates[1].first_per_label, 0.0);
  EXPECT_DOUBLE_EQ(fit.candidates[1].leave_one_out, 0.0);
  EXPECT_DOUBLE_EQ(fit.cross_validated_weight_max, 0.0);
}

TEST(ColourWeightFit, TheObjectiveIsTheExpectedFirstPerLabelShare) {
  // A = {0, 1, 2}, B = {3, 4}, C = {5}; colour the same everywhere, so that every weight below 1
  // ranks by the order alone and at 1 every reference ties.
  const double x = 0.0;  // a photo against itself: never used
  const Matrix order = {
      {x, 0.5, 1.5, 1.0, 2.0, 3.0},  // E = mean(1, 1/2 · 1) = 0.75; first
      {0.5, x, 0.6, 2.0, 2.0, 2.0},  // E = 1; first
      {1.5, 0.6, x, 1.0, 1.0, 0.8},  // own 1.5: no B above it; own 0.6: all above → E = 0.5
      {0.5, 2.0, 2.0, x, 1.0, 2.0},  // own 1.0: A's above it 2 of 3 → E = 2/3; A first: wrong
      {2.0, 2.0, 2.0, 1.0, x, 2.0},  // E = 1; first
      {1.0, 1.0, 1.0, 1.0, 1.0, x},  // a distractor: never a query
  };
  const Matrix colour(6, std::vector<double>(6, 1.0));
  const ColourWeightFit fit = FitColourWeight(order, colour, {"a", "a", "a", "b", "b", "c"});
  EXPECT_EQ(fit.queries, 5u);
  EXPECT_NEAR(fit.candidates[0].first_per_label, (0.75 + 1.0 + 0.5 + 2.0 / 3.0 + 1.0) / 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(fit.candidates[0].leave_one_out, 0.8);
  EXPECT_DOUBLE_EQ(fit.candidates.back().first_per_label, 0.0);
  // The best plateau is 0 … 0.95 (twenty candidates): its lower middle.
  EXPECT_DOUBLE_EQ(fit.weight(), 0.45);
}

TEST(ColourWeightFit, WrongInputIsAnError) {
  const Matrix m = Blocks(1.0, 0.9, 2.0);
  EXPECT_THROW(FitColourWeight(m, m, {"a", "b", "c", "d", "e", "f", "g", "h"}), Error)
      << "no place has two photos";
  EXPECT_THROW(FitColourWeight(m, Matrix(7, std::vector<double>(8, 1.0)), kBlockLabels), Error);
  ColourWeightFitOptions o;
  o.step = 0.0;
  EXPECT_THROW(FitColourWeight(m, m, kBlockLabels, o), Error);
}

}  // namespace
}  // namespace fp
