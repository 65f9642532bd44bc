// Reading CARMEN logs: FLASER lines, bad lines named, truncated gzip files reported.
#include "fp/simulation/carmen_log.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <string>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

using test::TempPath;

TEST(CarmenLog, ParsesFlaserAndNamesTheBadLine) {
  const std::string log =
      "# comment\n"
      "PARAM robot_frontlaser_offset 0.1 nohost 0\n"
      "FLASER 3 1.0 2.0 50 0.5 0.25 0.1 0 0 0 12.5 host 12.5\n"
      "ODOM 0 0 0 0 0 0 13 host 13\n"
      "FLASER 3 1.5 2.5 3.5 0.6 0.25 0.2 0 0 0 13.5 host 13.5\n";
  const auto scans = ParseCarmenLog(log, "test.log");
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans[0].ranges, (std::vector<float>{1.0f, 2.0f, 50.0f}));
  EXPECT_DOUBLE_EQ(scans[0].pose.x, 0.5);
  EXPECT_DOUBLE_EQ(scans[0].pose.phi, 0.1);
  EXPECT_DOUBLE_EQ(scans[0].timestamp, 12.5);
  EXPECT_DOUBLE_EQ(scans[0].laser.x, 0.1);
  EXPECT_EQ(scans[1].line, 5u);
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      ParseCarmenLog(text, "bad.log");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("ODOM 0 0 0\nFLASER 3 1.0 x 3.0 0 0 0 0 0 0 1\n").find("bad.log:2:"),
            std::string::npos);
  EXPECT_NE(error_of("FLASER 3 1.0 2.0\n").find("bad.log:1: FLASER: too few fields"),
            std::string::npos);
  EXPECT_NE(error_of("FLASER -3 1 2\n").find("bad.log:1:"), std::string::npos);
  EXPECT_NE(error_of("ODOM 0 0 0\n").find("no FLASER"), std::string::npos);
  EXPECT_THROW(ReadCarmenLog("/no/such/log.gz"), Error);
  // A truncated gzip file is reported, not silently cut short.
  const std::string gz = TempPath("cut.log.gz");
  {
    gzFile f = gzopen(gz.c_str(), "wb");
    std::string body;
    for (int i = 0; i < 2000; ++i)
      body += "FLASER 3 1 2 3 0 0 0 0 0 0 " + std::to_string(i) + " h 0\n";
    gzwrite(f, body.data(), static_cast<unsigned>(body.size()));
    gzclose(f);
  }
  const std::string whole = ReadWholeFile(gz);
  WriteFileAtomically(gz, whole.substr(0, whole.size() / 2));
  try {
    ReadCarmenLog(gz);
    ADD_FAILURE() << "no error for a truncated log";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fp
