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

TEST(OneLineMessage, CutsLongMessages) {
  EXPECT_EQ(OneLineMessage(std::string(1000, 'a'), 10), std::string(10, 'a') + "...");
}

}  // namespace
}  // namespace fp
