#include "fp/common/strict_number.h"

#include <gtest/gtest.h>

namespace fp {
namespace {

TEST(ParseStrictNumber, IntegersFitTheirTypeOrAreOutOfRange) {
  int v = 7;
  EXPECT_EQ(ParseStrictNumber("42", v), NumberStatus::kOk);
  EXPECT_EQ(v, 42);
  EXPECT_EQ(ParseStrictNumber("4294967296", v), NumberStatus::kOutOfRange);
  EXPECT_EQ(v, 42);  // unchanged, not wrapped
  EXPECT_EQ(ParseStrictNumber("1e300", v), NumberStatus::kNotANumber);
  EXPECT_EQ(ParseStrictNumber("3.5", v), NumberStatus::kNotANumber);
  EXPECT_EQ(ParseStrictNumber("", v), NumberStatus::kNotANumber);
  EXPECT_EQ(ParseStrictNumber(" 1", v), NumberStatus::kNotANumber);
}

TEST(ParseStrictNumber, RealsAreWholeAndFinite) {
  double d = 0;
  EXPECT_EQ(ParseStrictNumber("2.5", d), NumberStatus::kOk);
  EXPECT_EQ(d, 2.5);
  EXPECT_EQ(ParseStrictNumber("2kelvin", d), NumberStatus::kNotANumber);
  EXPECT_EQ(ParseStrictNumber("1e999", d), NumberStatus::kOutOfRange);
  EXPECT_EQ(ParseStrictNumber("inf", d), NumberStatus::kOutOfRange);
  EXPECT_EQ(ParseStrictNumber("nan", d), NumberStatus::kOutOfRange);
}

}  // namespace
}  // namespace fp
