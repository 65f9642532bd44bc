#include "fp/common/truth_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "fp/common/error.h"

namespace fp {
namespace {

std::string TempFile(const std::string& content) {
  char pattern[] = "/tmp/fp_truth_XXXXXX";
  const int fd = ::mkstemp(pattern);
  ::close(fd);
  std::ofstream(pattern, std::ios::binary) << content;
  return pattern;
}

// Found by the truth-file fuzz harness: a line of blanks that are not ' ', '\t' or '\r' is
// content to the line reader but has no field; it was read past the end of the fields (UBSan).
TEST(TruthIo, ALineOfOtherBlanksIsSkipped) {
  const std::string path = TempFile("\v\n\f \n1700000000.0 1 2 0.5 3 -1\n");
  const auto records = ReadTruthFile(path);
  std::remove(path.c_str());
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].room, 3);
}

TEST(TruthIo, NumbersThatDoNotFitAreErrors) {
  const std::string path = TempFile("1700000000.0 1 2 0.5 4294967296 -1\n");
  EXPECT_THROW(ReadTruthFile(path), Error);
  std::remove(path.c_str());
}

// A pose far out is written whole: a fixed buffer cut its line, which merged with the next.
TEST(TruthIo, AHugePoseIsWrittenOnItsOwnLine) {
  TruthRecord far;
  far.timestamp = 1700000000.0;
  far.pose = {1e300, -1e300, 0.5};
  TruthRecord next = far;
  next.timestamp += 1.0;
  next.pose = {1.0, 2.0, 0.0};
  const std::string path = TempFile(FormatTruth({far, next}, {}));
  const auto records = ReadTruthFile(path);
  std::remove(path.c_str());
  ASSERT_EQ(records.size(), 2u);
  EXPECT_DOUBLE_EQ(records[0].pose.x, 1e300);
  EXPECT_DOUBLE_EQ(records[1].pose.y, 2.0);
}

}  // namespace
}  // namespace fp
