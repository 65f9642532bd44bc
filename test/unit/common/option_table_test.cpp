#include "fp/common/option_table.h"

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "fp/common/error.h"

namespace fp {
namespace {

enum class Shape { kRound, kSquare };

struct Inner {
  double low = 1.0;
};

// An options struct with a key of every kind.
struct DemoOptions : public TableOptions<DemoOptions> {
  static constexpr const char* kSection = "demo";
  double ratio = 0.5;
  int count = 3;
  bool enabled = true;
  std::string label = "plain";
  Shape shape = Shape::kRound;
  Inner inner;
  double high = 2.0;

  static const OptionTable<DemoOptions>& Table() {
    static const OptionTable<DemoOptions> table{{
        RealKey("ratio", &DemoOptions::ratio, Interval('(', 0, 1, ']')),
        IntegerKey("count", &DemoOptions::count, AtLeast(0), "0 = none"),
        BoolKey("enabled", &DemoOptions::enabled),
        StringKey("label", &DemoOptions::label),
        EnumerationKey("shape", &DemoOptions::shape,
                       {{"round", Shape::kRound}, {"square", Shape::kSquare}}),
        RealKey("inner_low", &DemoOptions::inner, &Inner::low),
        RealKey("high", &DemoOptions::high),
    }};
    return table;
  }
  void Validate() const {
    Table().Validate(*this);
    Table().RequireBelow(*this, "inner_low", "high");
  }
};

// The error loading `key = value` into the defaults gives ("" if none).
std::string LoadError(const std::string& key, const std::string& value) {
  mrpt::config::CConfigFileMemory ini;
  ini.setContent("[demo]\n" + key + " = " + value + "\n");
  DemoOptions o;
  try {
    o.loadFromConfigFile(ini, "demo");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

DemoOptions Loaded(const std::string& key, const std::string& value) {
  mrpt::config::CConfigFileMemory ini;
  ini.setContent("[demo]\n" + key + " = " + value + "\n");
  DemoOptions o;
  o.loadFromConfigFile(ini, "demo");
  return o;
}

std::string Saved(const DemoOptions& o) {
  mrpt::config::CConfigFileMemory ini;
  o.saveToConfigFile(ini, "demo");
  std::string text;
  ini.getContent(text);
  return text;
}

TEST(OptionTable, ListsItsKeysInOrder) {
  const std::vector<std::string> keys{"ratio", "count",     "enabled", "label",
                                      "shape", "inner_low", "high"};
  EXPECT_EQ(DemoOptions::Table().Keys(), keys);
  EXPECT_EQ(DemoOptions::Table().section(), "demo");
}

TEST(OptionTable, ValuesThatAreNotEntirelyOfTheirKindAreErrorsNamingSectionKeyAndValue) {
  EXPECT_EQ(LoadError("ratio", "abc"), "[demo] ratio=abc: not a number");
  EXPECT_EQ(LoadError("ratio", "0.2kelvin"), "[demo] ratio=0.2kelvin: not a number");
  EXPECT_EQ(LoadError("ratio", ""), "[demo] ratio=: not a number");
  EXPECT_EQ(LoadError("ratio", "0.5 0.6"), "[demo] ratio=0.5 0.6: not a number");
  EXPECT_EQ(LoadError("ratio", "1e999"), "[demo] ratio=1e999: out of the range of a double");
  EXPECT_EQ(LoadError("ratio", "inf"), "[demo] ratio=inf: not a finite number");
  EXPECT_EQ(LoadError("ratio", "nan"), "[demo] ratio=nan: not a finite number");
  EXPECT_EQ(LoadError("ratio", "+-0.5"), "[demo] ratio=+-0.5: not a number");
  EXPECT_EQ(LoadError("count", "3.5"), "[demo] count=3.5: not an integer");
  EXPECT_EQ(LoadError("count", "1e3"), "[demo] count=1e3: not an integer");
  EXPECT_EQ(LoadError("count", "2147483648"),
            "[demo] count=2147483648: out of the integer range [-2147483648, 2147483647]");
  EXPECT_EQ(LoadError("enabled", "maybe"),
            "[demo] enabled=maybe: not a boolean (use true, false, yes, no, 1 or 0)");
  EXPECT_EQ(LoadError("enabled", "2"),
            "[demo] enabled=2: not a boolean (use true, false, yes, no, 1 or 0)");
  EXPECT_EQ(LoadError("shape", "oval"), "[demo] shape=oval: use round or square");
  EXPECT_EQ(LoadError("shape", "Round"), "[demo] shape=Round: use round or square");
}

TEST(OptionTable, ReadsWhatMrptWritesAndPeopleWrite) {
  EXPECT_EQ(Loaded("ratio", "0.25").ratio, 0.25);
  EXPECT_EQ(Loaded("ratio", "+.75").ratio, 0.75);
  EXPECT_EQ(Loaded("ratio", "2.500000e-01").ratio, 0.25);  // MRPT's write(double)
  EXPECT_EQ(Loaded("ratio", "0.25  // a comment").ratio, 0.25);
  EXPECT_EQ(Loaded("count", "+7").count, 7);
  EXPECT_EQ(Loaded("count", "-0").count, 0);
  EXPECT_EQ(Loaded("high", "1e3").high, 1000.0);
  for (const char* yes : {"true", "TRUE", "Yes", "1"}) EXPECT_TRUE(Loaded("enabled", yes).enabled);
  for (const char* no : {"false", "False", "NO", "0"}) EXPECT_FALSE(Loaded("enabled", no).enabled);
  EXPECT_EQ(Loaded("label", "two words").label, "two words");
  EXPECT_EQ(Loaded("shape", "square").shape, Shape::kSquare);
  EXPECT_EQ(Loaded("inner_low", "1.5").inner.low, 1.5);
  // Keys the section does not hold keep their values.
  const DemoOptions o = Loaded("count", "9");
  EXPECT_EQ(o.ratio, 0.5);
  EXPECT_EQ(o.label, "plain");
}

TEST(OptionTable, SaveIsExactSoSaveThenLoadGivesIdenticalOptions) {
  EXPECT_EQ(Saved(DemoOptions()),
            "[demo]\nratio = 0.5\ncount = 3\nenabled = true\nlabel = plain\nshape = round\n"
            "inner_low = 1\nhigh = 2\n");
  DemoOptions o;
  o.ratio = 0.1 + 0.2;  // 0.30000000000000004: MRPT's write(double) would keep 0.300000
  o.count = -2147483647 - 1;
  o.enabled = false;
  o.label = "x y";
  o.shape = Shape::kSquare;
  o.inner.low = 1.0 / 3.0;
  o.high = 12345678.9;
  mrpt::config::CConfigFileMemory ini;
  DemoOptions::Table().Save(ini, "demo", o);
  DemoOptions back;
  DemoOptions::Table().Load(ini, "demo", back);
  EXPECT_EQ(back.ratio, o.ratio);
  EXPECT_EQ(back.count, o.count);
  EXPECT_EQ(back.enabled, o.enabled);
  EXPECT_EQ(back.label, o.label);
  EXPECT_EQ(back.shape, o.shape);
  EXPECT_EQ(back.inner.low, o.inner.low);
  EXPECT_EQ(back.high, o.high);
  EXPECT_EQ(Saved(back), Saved(o));
  EXPECT_EQ(DemoOptions::Table().Text(o, "ratio"), "0.30000000000000004");
}

TEST(OptionTable, ValidateChecksRangesAndFinitenessInOneFormat) {
  const auto error = [](const DemoOptions& o) -> std::string {
    try {
      o.Validate();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  DemoOptions o;
  EXPECT_EQ(error(o), "");
  o.ratio = 0.0;
  EXPECT_EQ(error(o), "[demo] ratio=0: must be in (0, 1]");
  o.ratio = 1.0;
  o.count = -1;
  EXPECT_EQ(error(o), "[demo] count=-1: must be >= 0 (0 = none)");
  o.count = 0;
  o.high = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error(o), "[demo] high=inf: must be finite");
  o.high = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error(o), "[demo] high=nan: must be finite");
  o.high = 1.0;
  EXPECT_EQ(error(o), "[demo] inner_low=1: must be < high=1");
  o.high = 2.0;
  o.shape = static_cast<Shape>(7);
  EXPECT_EQ(error(o), "[demo] shape=7: use round or square");
  // Loading validates: a value in range for its key but not with the others is an error too.
  EXPECT_EQ(LoadError("ratio", "1.5"), "[demo] ratio=1.5: must be in (0, 1]");
  EXPECT_EQ(LoadError("inner_low", "2"), "[demo] inner_low=2: must be < high=2");
  try {
    DemoOptions::Table().Reject(DemoOptions(), "count", "must be odd");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "[demo] count=3: must be odd");
  }
}

TEST(OptionRange, DescribesItselfAsTheMessagesSayIt) {
  EXPECT_EQ(Above(0).Describe(), "> 0");
  EXPECT_EQ(AtLeast(0.5).Describe(), ">= 0.5");
  EXPECT_EQ(Below(90).Describe(), "< 90");
  EXPECT_EQ(AtMost(1).Describe(), "<= 1");
  EXPECT_EQ(Interval('[', 0, 180, ')').Describe(), "in [0, 180)");
  EXPECT_EQ(Interval('(', -90, 90, ')').Describe(), "in (-90, 90)");
  EXPECT_EQ(OptionRange().Describe(), "");
  EXPECT_TRUE(Interval('[', 0, 1, ')').Contains(0.0));
  EXPECT_FALSE(Interval('[', 0, 1, ')').Contains(1.0));
  EXPECT_FALSE(AtLeast(0).Contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_THROW(Interval('{', 0, 1, ']'), std::invalid_argument);
}

}  // namespace
}  // namespace fp
