// The tools' frame (fp/tools/app.h): what a command line makes a tool do, and the exit status
// and message it ends with.
#include "fp/tools/app.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "fp/common/error.h"
#include "fp/test/launch_app.h"

namespace fp {
namespace {

// A tool with one required option whose Run counts its calls, or fails when told to.
class CountingApp : public App {
 public:
  CountingApp()
      : App("counting", "counting: a test tool."),
        input_("i", "input", "Input", true, "", "IN", cmd()),
        count_("k", "count", "A count", false, 1, "K", cmd()) {
    RetireLetter('o', "the output is -i");
    KeepOldName("number", "count");
  }
  void Run() override {
    ++runs;
    if (input_.getValue() == "bad") throw Error("bad: not a good input");
  }
  int runs = 0;

 private:
  TCLAP::ValueArg<std::string> input_;
  TCLAP::ValueArg<unsigned> count_;
};

using Outcome = test::LaunchOutcome;
using test::Launch;

TEST(App, RunsWhenTheCommandLineIsRight) {
  CountingApp app;
  const Outcome o = Launch(app, {"-i", "x", "-k", "3"});
  EXPECT_EQ(o.status, kExitOk);
  EXPECT_EQ(o.err, "");
  EXPECT_EQ(app.runs, 1);
}

TEST(App, HelpPrintsAndRunsNothing) {
  CountingApp app;
  testing::internal::CaptureStdout();
  const Outcome o = Launch(app, {"-i", "x", "--help"});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(o.status, kExitOk);
  EXPECT_EQ(app.runs, 0);
  EXPECT_NE(out.find("--input"), std::string::npos) << out;
}

TEST(App, AMalformedCommandLineRunsNothingAndNamesTheOption) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"-i", "x", "--map_out", "m"},  // a mistyped option
                                             {"-k", "2"},  // the required option missing
                                             {"-i", "x", "-k", "99999999999"},  // out of range
                                             {"-i", "x", "-k", "two"}}) {
    CountingApp app;
    const Outcome o = Launch(app, args);
    EXPECT_EQ(o.status, kExitUsage) << args[0] << " " << args[1];
    EXPECT_EQ(app.runs, 0);
    EXPECT_EQ(o.err.rfind("counting: ", 0), 0u) << o.err;
    EXPECT_NE(o.err.find("--help"), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
  CountingApp app;
  EXPECT_NE(Launch(app, {"-i", "x", "--map_out", "m"}).err.find("--map_out"), std::string::npos);
}

TEST(App, ARetiredLetterIsStatusTwoWithItsHintButNotAsAValue) {
  CountingApp retired;
  const Outcome o = Launch(retired, {"-i", "x", "-o", "y"});
  EXPECT_EQ(o.status, kExitUsage);
  EXPECT_EQ(retired.runs, 0);
  EXPECT_NE(o.err.find("counting: -o: no longer an option of counting"), std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("the output is -i"), std::string::npos) << o.err;
  // The value of -i, or anything after "--", is not an option.
  CountingApp value;
  EXPECT_EQ(Launch(value, {"-i", "-o"}).status, kExitOk);
  EXPECT_EQ(value.runs, 1);
}

TEST(App, AnOldLongNameIsReadAsTheNewOne) {
  CountingApp app;
  EXPECT_EQ(Launch(app, {"-i", "x", "--number", "3"}).status, kExitOk);
  EXPECT_EQ(app.runs, 1);
  // Not as a value: "--number" given to -i is the input's name.
  CountingApp value;
  EXPECT_EQ(Launch(value, {"-i", "--number"}).status, kExitOk);
}

TEST(App, ABadInputIsOneLineAndStatusOne) {
  CountingApp app;
  const Outcome o = Launch(app, {"-i", "bad"});
  EXPECT_EQ(o.status, kExitFailure);
  EXPECT_EQ(o.err, "counting: bad: not a good input\n");
}

}  // namespace
}  // namespace fp
