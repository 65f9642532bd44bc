#include "fp/common/error_text.h"

#include <gtest/gtest.h>

namespace fp {
namespace {

TEST(OneLineMessage, DropsMrptsBannerLocationAndBacktrace) {
  const std::string mrpt =
      "x.rawlog: rawlog entry 0: ==== MRPT exception ====\nMessage:  Stored object has class "
      "'PNG\r\n\x1a\n' which is not registered!\nLocation: /usr/include/mrpt/CArchive.h:207: "
      "[...]\nCall stack backtrace:\n[0] 0x55 foo\n";
  EXPECT_EQ(OneLineMessage(mrpt),
            "x.rawlog: rawlog entry 0: Stored object has class 'PNG \\x1A ' which is not "
            "registered!");
}

TEST(OneLineMessage, EscapesBinaryBytesAndKeepsUtf8) {
  const char text[] = "r.fp:1: '\x01\xff\x7f' bearing 2π";
  EXPECT_EQ(OneLineMessage(std::string(text, sizeof text - 1)),
            "r.fp:1: '\\x01\\xFF\\x7F' bearing 2π");
}

// A long value echoed (a path, a config value of 1 MB) keeps its start and end, and the
// problem said after it stays in the line.
TEST(OneLineMessage, ShortensALongEchoedValueAndKeepsTheProblem) {
  const std::string path = "/data/" + std::string(620, 'p') + "/run.rawlog";
  const std::string out = OneLineMessage(path + ": rawlog file is empty");
  EXPECT_LE(out.size(), 600u);
  EXPECT_EQ(out.rfind("/data/pp", 0), 0u) << out;
  EXPECT_NE(out.find("pp...pp"), std::string::npos) << out;
  EXPECT_NE(out.find("pp/run.rawlog: rawlog file is empty"), std::string::npos) << out;
  const std::string labels = "[rawlog] laser_labels: empty label in '" + std::string(1 << 20, 'a') +
                             ",,b' (give each label once)";
  const std::string cut = OneLineMessage(labels);
  EXPECT_LE(cut.size(), 600u);
  EXPECT_EQ(cut.rfind("[rawlog] laser_labels: empty label in 'aaa", 0), 0u) << cut;
  EXPECT_NE(cut.find("aaa,,b' (give each label once)"), std::string::npos) << cut;
}

// Many words: the start and the end of the line, around " ... ".
TEST(OneLineMessage, CutsALineOfManyWordsInItsMiddle) {
  std::string text = "file.fp:3: start";
  for (int i = 0; i < 300; ++i) text += " word";
  text += " the problem";
  const std::string out = OneLineMessage(text);
  EXPECT_LE(out.size(), 605u);
  EXPECT_EQ(out.rfind("file.fp:3: start word", 0), 0u) << out;
  EXPECT_NE(out.find(" ... "), std::string::npos) << out;
  EXPECT_EQ(out.substr(out.size() - 12), " the problem") << out;
}

// A cut never splits a UTF-8 character.
TEST(OneLineMessage, CutsBetweenUtf8Characters) {
  std::string word;
  for (int i = 0; i < 400; ++i) word += "\xC3\xA9";  // é, two bytes
  const std::string out = OneLineMessage("x: " + word + " y", 600);
  ASSERT_NE(out.find("..."), std::string::npos) << out;
  // Valid UTF-8 throughout: each lead byte 0xC3 is followed by its continuation byte.
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto b = static_cast<unsigned char>(out[i]);
    if (b == 0xC3) {
      ASSERT_LT(i + 1, out.size());
      EXPECT_EQ(static_cast<unsigned char>(out[i + 1]), 0xA9u) << i;
      ++i;
    } else {
      EXPECT_LT(b, 0x80u) << "a cut character at byte " << i;
    }
  }
}

}  // namespace
}  // namespace fp
