// The six tools (fp/tools/apps.h) on command lines: help, a run on the demo fingerprints, and
// errors that name the option or the file.
#include "fp/tools/apps.h"

#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <string>

#include "fp/common/atomic_file.h"
#include "fp/test/launch_app.h"

namespace fp {
namespace {

using Outcome = test::LaunchOutcome;
using test::Launch;

TEST(Tools, TopoSlamHelpCreatesNothing) {
  const std::string dir = mrpt::system::getTempFileName() + "_help_out";
  testing::internal::CaptureStdout();
  const Outcome o = Launch(*MakeTopoSlamApp(), {"-i", "missing.rawlog", "-o", dir, "--help"});
  testing::internal::GetCapturedStdout();
  EXPECT_EQ(o.status, kExitOk);
  EXPECT_FALSE(mrpt::system::directoryExists(dir));
}

TEST(Tools, FpMatchRanksTheDemoFingerprints) {
  const std::string json = mrpt::system::getTempFileName() + "_match.json";
  const std::string demo = std::string(FP_SOURCE_DIR) + "/datasets/demo/";
  testing::internal::CaptureStdout();
  const Outcome o = Launch(*MakeFpMatchApp(), {"-r", demo + "references.fp", "-q",
                                               demo + "queries.fp", "-k", "2", "--json", json});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(o.status, kExitOk) << o.err;
  EXPECT_FALSE(out.empty());
  EXPECT_TRUE(mrpt::system::fileExists(json));
  mrpt::system::deleteFile(json);
}

TEST(Tools, FpEvalLeavesOneOutOfTheDemoQueries) {
  // The demo queries: three places, three fingerprints each; every one a query against the
  // eight others.
  const std::string json = mrpt::system::getTempFileName() + "_eval.json";
  const std::string demo = std::string(FP_SOURCE_DIR) + "/datasets/demo/";
  testing::internal::CaptureStdout();
  const Outcome o = Launch(
      *MakeFpEvalApp(), {"-i", demo + "queries.fp", "--protocol", "leave-one-out", "--json", json});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(o.status, kExitOk) << o.err;
  EXPECT_NE(out.find("protocol: leave-one-out"), std::string::npos) << out;
  EXPECT_NE(out.find("9 references (each query's own entry held out), 9 queries"),
            std::string::npos)
      << out;
  const std::string report = ReadWholeFile(json);
  EXPECT_NE(report.find("\"protocol\": \"leave-one-out\""), std::string::npos) << report;
  mrpt::system::deleteFile(json);
}

TEST(Tools, ErrorsNameTheOptionOrTheFile) {
  EXPECT_EQ(Launch(*MakeFpMatchApp(), {"-r", "a.fp", "-q", "b.fp", "-k", "99999999999"}).status,
            kExitUsage);
  const Outcome missing = Launch(*MakeFpMatchApp(), {"-r", "no_such.fp", "-q", "b.fp"});
  EXPECT_EQ(missing.status, kExitFailure);
  EXPECT_NE(missing.err.find("no_such.fp"), std::string::npos) << missing.err;
  const Outcome eval = Launch(*MakeFpEvalApp(), {"-r", "first-per-label"});
  EXPECT_EQ(eval.status, kExitFailure);
  EXPECT_NE(eval.err.find("needs -i"), std::string::npos) << eval.err;
  const Outcome protocol = Launch(*MakeFpEvalApp(), {"-i", "x.fp", "--protocol", "every-other"});
  EXPECT_EQ(protocol.status, kExitFailure);
  EXPECT_NE(protocol.err.find("--protocol: unknown protocol 'every-other'"), std::string::npos)
      << protocol.err;
  const Outcome rooms =
      Launch(*MakeFpSimulateApp(), {"-f", "plan.png", "--rooms", "abc", "-o", "x"});
  EXPECT_EQ(rooms.status, kExitFailure);
  EXPECT_NE(rooms.err.find("--rooms 'abc'"), std::string::npos) << rooms.err;
  const Outcome kind =
      Launch(*MakeFpSimulateApp(), {"-f", "plan.png", "--room-kind", "largest", "-o", "x"});
  EXPECT_EQ(kind.status, kExitUsage);
  EXPECT_NE(kind.err.find("--room-kind 'largest'"), std::string::npos) << kind.err;
  const Outcome size =
      Launch(*MakeFpSimulateApp(), {"-f", "p.png", "--panorama", "10y5", "-o", "x"});
  EXPECT_EQ(size.status, kExitFailure);
  EXPECT_NE(size.err.find("--panorama: '10y5'"), std::string::npos) << size.err;
  const Outcome both =
      Launch(*MakeFpExtractApp(), {"-i", "a.rawlog", "--images", "b.csv", "-o", "x"});
  EXPECT_EQ(both.status, kExitUsage) << both.err;
}

}  // namespace
}  // namespace fp
