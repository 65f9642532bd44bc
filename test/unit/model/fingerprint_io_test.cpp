#include "fp/model/fingerprint_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

Fingerprint RandomFingerprint(std::mt19937& rng) {
  std::uniform_int_distribution<int> len(0, 40);
  std::uniform_int_distribution<int> sym(0, kSymbolCount - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Fingerprint f;
  f.id = "place " + std::to_string(rng() % 1000) + "%=x";
  f.label = (rng() % 2) ? "room_" + std::to_string(rng() % 9) : "";
  if (rng() % 2) f.pose = Pose2D{unit(rng) * 100 - 50, unit(rng) * 1e-7, unit(rng) * 6};
  const int n = len(rng);
  std::vector<double> bearings;
  for (int i = 0; i < n; ++i) bearings.push_back(WrapBearing(unit(rng) * 2 * M_PI));
  std::sort(bearings.begin(), bearings.end());
  for (int i = 0; i < n; ++i) {
    f.features.push_back(Feature{SymbolAt(sym(rng)), bearings[i], unit(rng), unit(rng) * 300, {}});
  }
  return f;
}

TEST(FingerprintIo, ParseOfFormatIsIdentity) {
  std::mt19937 rng(7);
  for (int t = 0; t < 500; ++t) {
    const Fingerprint f = RandomFingerprint(rng);
    const std::string line = FormatFingerprint(f);
    EXPECT_EQ(ParseFingerprint(line), f) << line;
  }
}

// Some features with an appearance of 1..kMaxAppearance components (the optional field).
Fingerprint WithAppearances(std::mt19937& rng, Fingerprint f) {
  std::uniform_real_distribution<float> lab(-100.0f, 100.0f);
  for (Feature& x : f.features) {
    if (rng() % 3 == 0) continue;
    std::vector<float> values(1 + rng() % kMaxAppearance);
    for (float& v : values) v = lab(rng);
    x.appearance = Appearance(std::move(values));
  }
  return f;
}

TEST(FingerprintIo, AppearancesReadBackExactly) {
  std::mt19937 rng(11);
  int with_field = 0;
  for (int t = 0; t < 300; ++t) {
    const Fingerprint f = WithAppearances(rng, RandomFingerprint(rng));
    const std::string line = FormatFingerprint(f);
    with_field += line.find(" appearance=") != std::string::npos;
    EXPECT_EQ(ParseFingerprint(line), f) << line;
  }
  EXPECT_GT(with_field, 200);
}

TEST(FingerprintIo, WithoutAppearancesTheLineIsAsBefore) {
  const std::string old = "id=a symbols=vAn u=0.9,0.8,0.5 bearing=0.1,1,2 value=3,0.5,1";
  const Fingerprint f = ParseFingerprint(old);
  for (const Feature& x : f.features) EXPECT_TRUE(x.appearance.empty());
  EXPECT_EQ(FormatFingerprint(f), old);
  const Fingerprint g = ParseFingerprint(old + " appearance=1:2:3:4:5:6,-7.5,");
  EXPECT_EQ(g.features[0].appearance.size(), 6u);
  EXPECT_EQ(g.features[0].appearance[5], 6.0f);
  EXPECT_EQ(g.features[1].appearance.size(), 1u);
  EXPECT_EQ(g.features[1].appearance[0], -7.5f);
  EXPECT_TRUE(g.features[2].appearance.empty());
}

// Each `base + tail` fails to parse as line 4 of f.fp, and the message names the place and
// the reason.
void ExpectEachTailFails(
    const std::string& base,
    const std::vector<std::pair<std::string, std::string>>& tails_and_reasons) {
  for (const auto& [tail, reason] : tails_and_reasons) {
    try {
      ParseFingerprint(base + tail, "f.fp", 4);
      ADD_FAILURE() << tail << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("f.fp:4"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  }
}

TEST(FingerprintIo, MalformedAppearancesAreNamed) {
  ExpectEachTailFails("symbols=vv u=1,1 bearing=0,1 value=0,0 appearance=",
                      {{"1:2", "'appearance' has 1 numbers for 2 symbols"},
                       {"1:2,3,4", "'appearance' has 3 numbers for 2 symbols"},
                       {"1:2:3:4:5:6:7:8:9:10:11:12:13,", "more than 12 numbers"},
                       {"1:x,2", "'appearance': 'x' is not a number"},
                       {"1::2,3", "'appearance': '' is not a number"}});
}

TEST(FingerprintIo, RingsReadBackExactlyAndOnlyRingsOtherThanZeroWriteTheField) {
  std::mt19937 rng(12);
  int with_field = 0;
  for (int t = 0; t < 300; ++t) {
    Fingerprint f = RandomFingerprint(rng);
    // Ring 0 mostly, else any ring (a lower band, band layers: feature.h).
    for (Feature& x : f.features) {
      x.ring = static_cast<std::uint8_t>(rng() % 3 == 0 ? 1 + rng() % (kRingCount - 1) : 0);
    }
    const std::string line = FormatFingerprint(f);
    const bool any_lower = std::any_of(f.features.begin(), f.features.end(),
                                       [](const Feature& x) { return x.ring != 0; });
    EXPECT_EQ(line.find(" ring=") != std::string::npos, any_lower) << line;
    with_field += any_lower;
    EXPECT_EQ(ParseFingerprint(line), f) << line;
  }
  EXPECT_GT(with_field, 200);
  const Fingerprint g = ParseFingerprint("symbols=vAn u=1,1,1 bearing=0,1,2 ring=0,1,17");
  EXPECT_EQ(g.features[0].ring, 0);
  EXPECT_EQ(g.features[1].ring, 1);
  EXPECT_EQ(g.features[2].ring, 17);
}

TEST(FingerprintIo, MalformedRingsAreNamed) {
  static_assert(kRingCount == 18, "the messages below name the last ring, 17");
  ExpectEachTailFails("symbols=vv u=1,1 bearing=0,1 ring=",
                      {{"1", "'ring' has 1 numbers for 2 symbols"},
                       {"0,18", "ring must be an integer in [0, 17] (feature 2)"},
                       {"-1,0", "ring must be an integer in [0, 17] (feature 1)"},
                       {"0,0.5", "'ring': '0.5' is not an integer"},
                       {"1.0,0", "'ring': '1.0' is not an integer"},
                       {"0,1e0", "'ring': '1e0' is not an integer"},
                       {"0,x", "'ring': 'x' is not an integer"}});
}

TEST(FingerprintIo, ReadsFileWithCommentsAndBlankLines) {
  std::istringstream in(
      "# header\n\n"
      "id=a label=r1 symbols=cn u=0.5,0.2 bearing=0,3 value=1,3\n"
      "   # indented comment\n"
      "symbols= u= bearing=\n");
  std::vector<std::size_t> lines;
  const auto fps = ReadFingerprints(in, "mem.fp", &lines);
  ASSERT_EQ(fps.size(), 2u);
  EXPECT_EQ(fps[0].symbols(), "cn");
  EXPECT_EQ(fps[0].label, "r1");
  EXPECT_TRUE(fps[1].empty());
  // Each record's line in the file, comments and blank lines counted.
  EXPECT_EQ(lines, (std::vector<std::size_t>{3, 5}));
}

void ExpectParseError(const std::string& line, const std::string& reason) {
  std::istringstream in("# first\n" + line + "\n");
  try {
    ReadFingerprints(in, "bad.fp");
    FAIL() << "no error for: " << line;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.fp:2: ", 0), 0u) << what;
    EXPECT_NE(what.find(reason), std::string::npos) << what;
  }
}

TEST(FingerprintIo, MalformedLinesNameFileLineAndReason) {
  ExpectParseError("symbols=cc u=1 bearing=0,1", "'u' has 1 numbers for 2 symbols");
  ExpectParseError("symbols=cx u=1,1 bearing=0,1", "symbol 'x' is not in the alphabet");
  ExpectParseError("symbols=c u=1.5 bearing=0", "uncertainty outside [0, 1]");
  ExpectParseError("symbols=c u=1 bearing=7", "bearing outside");
  ExpectParseError("symbols=cc u=1,1 bearing=2,1", "not in increasing order");
  ExpectParseError("symbols=c u=abc bearing=0", "is not a number");
  ExpectParseError("symbols=c u=nan bearing=0", "non-finite");
  ExpectParseError("symbols=c bearing=0", "missing field 'u'");
  ExpectParseError("symbols=c u=1 bearing=0 colour=red", "unknown field 'colour'");
  ExpectParseError("symbols=c u=1 u=1 bearing=0", "repeated");
  ExpectParseError("symbols=c u=1 bearing=0 pose=1,2", "'pose' needs 3 numbers");
  ExpectParseError("hello", "expected key=value");
  ExpectParseError("id=a%4 symbols= u= bearing=", "bad %XX escape");
}

TEST(FingerprintIo, MissingFileIsNamed) {
  try {
    ReadFingerprintFile("/nonexistent/x.fp");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.fp"), std::string::npos);
  }
}

TEST(FingerprintIo, WriteIsAtomicAndReadsBack) {
  const std::string path = test::TempPath("fp_io_test.fp");
  std::mt19937 rng(3);
  std::vector<Fingerprint> fps = {RandomFingerprint(rng), RandomFingerprint(rng)};
  WriteFingerprintFile(path, fps);
  EXPECT_EQ(ReadFingerprintFile(path), fps);
  // A failed write (folder missing) leaves nothing behind and throws naming the path.
  EXPECT_THROW(WriteFileAtomically("/nonexistent-dir/x.fp", "x"), Error);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace fp
