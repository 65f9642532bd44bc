#include "fp/common/line_reader.h"

#include <gtest/gtest.h>

#include "fp/common/error.h"

#include <sstream>
#include <utility>
#include <vector>

namespace fp {
namespace {

TEST(ContentLineReader, SkipsBlankAndCommentLinesAndCountsEveryLine) {
  std::istringstream in(
      "# header\n\nfirst\n   \t\r\n  # indented comment\r\n  second # not a comment\nlast");
  ContentLineReader lines(in, "x.txt");
  std::vector<std::pair<std::size_t, std::string>> got;
  std::string line;
  EXPECT_EQ(lines.number(), 0u);
  while (lines.Next(line)) got.emplace_back(lines.number(), line);
  const std::vector<std::pair<std::size_t, std::string>> want{
      {3, "first"}, {6, "  second # not a comment"}, {7, "last"}};
  EXPECT_EQ(got, want);
  EXPECT_FALSE(lines.Next(line));
}

TEST(ContentLineReader, AFailingStreamIsAnErrorNamingTheFile) {
  std::istringstream in("a\nb\n");
  ContentLineReader lines(in, "broken.fp");
  std::string line;
  ASSERT_TRUE(lines.Next(line));
  in.setstate(std::ios::badbit);
  try {
    lines.Next(line);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "broken.fp: read error after line 1");
  }
}

}  // namespace
}  // namespace fp
