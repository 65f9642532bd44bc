// What every tool's --help shows (docs/tools.md "Help"): the required options first, marked as
// required; the others in the order they were declared, each with its default where it has one
// (the one declared, not one given before --help); and the example command line last, one of
// those its page (apps/<tool>/README.md "Example") runs.

// GCC 12 with ASan reports -Wmaybe-uninitialized inside libstdc++'s std::regex (its NFA states'
// std::function, inlined from <regex>): a false positive of the standard library's own code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fp/test/launch_app.h"
#include "fp/test/source_dir.h"
#include "fp/tools/apps.h"

namespace fp {
namespace {

std::string Help(App& app, std::vector<std::string> args) {
  args.emplace_back("--help");
  testing::internal::CaptureStdout();
  const int status = test::Launch(app, args).status;
  EXPECT_EQ(status, kExitOk) << app.name();
  return testing::internal::GetCapturedStdout();
}

// The command lines of `tool` in its page's example block, continuation lines joined, $D set
// as the block sets it, and the build folder's path dropped: "topo-slam -i ...".
std::set<std::string> PageExamples(const std::string& tool) {
  std::ifstream page(test::SourceDir() + "/apps/" + tool + "/README.md");
  std::set<std::string> lines;
  bool in_block = false;
  std::string d, pending;
  for (std::string l; std::getline(page, l);) {
    if (l == "<!-- example: begin -->") in_block = true;
    if (l == "<!-- example: end -->") in_block = false;
    if (!in_block || l.rfind("```", 0) == 0) continue;
    if (l.rfind("D=", 0) == 0) d = l.substr(2);
    if (!l.empty() && l.back() == '\\') {
      pending += l.substr(0, l.size() - 1);
      continue;
    }
    std::string line = pending + l;
    pending.clear();
    line = std::regex_replace(line, std::regex(R"(\$D\b)"), d);
    line = std::regex_replace(line, std::regex(R"(\s+)"), " ");
    const std::string prefix = "./build/apps/" + tool + "/";
    if (line.rfind(prefix + tool + " ", 0) == 0) lines.insert(line.substr(prefix.size()));
  }
  return lines;
}

TEST(Help, ExampleIsOneOfItsPagesCommandLines) {
  for (const auto& make : {MakeTopoSlamApp, MakeFpSimulateApp, MakeFpExtractApp, MakeFpMatchApp,
                           MakeFpEvalApp, MakeFpCalibrateApp}) {
    const auto app = make();
    const std::string help = Help(*app, {});
    std::smatch m;
    ASSERT_TRUE(std::regex_search(help, m, std::regex(R"(\nExample [^\n]*:\n\n   ([^\n]+)\n)")))
        << help;
    const std::set<std::string> page = PageExamples(app->name());
    ASSERT_FALSE(page.empty()) << app->name() << ": no example on its page";
    EXPECT_EQ(page.count(m[1].str()), 1u)
        << app->name() << ": --help's example '" << m[1].str() << "' is not on its page";
    // The example is the last thing shown.
    EXPECT_EQ(help.find_first_not_of('\n', m.position(0) + m.length(0)), std::string::npos);
  }
}

TEST(Help, RequiredFirstThenDeclarationOrderWithDefaults) {
  const auto app = MakeTopoSlamApp();
  const std::string help = Help(*app, {"--radius", "7"});
  const auto at = [&help](const std::string& s) { return help.find(s); };
  ASSERT_NE(at("\nRequired:\n"), std::string::npos) << help;
  ASSERT_NE(at("\nOptions:\n"), std::string::npos) << help;
  // Required, marked, in declaration order: --input, then --out-dir.
  EXPECT_LT(at("--input <IN.rawlog>\n     (required)"), at("--out-dir <DIR>\n     (required)"));
  EXPECT_LT(at("--out-dir <DIR>"), at("\nOptions:\n"));
  // The others as declared: --truth, --config, --map-in, --map-out, --radius, ...
  std::size_t last = at("\nOptions:\n");
  for (const char* option : {"--truth <", "--config <", "--map-in <", "--map-out <", "--radius <",
                             "--floorplan <", "--floorplan-resolution <", "--quiet", "--help"}) {
    EXPECT_GT(at(option), last) << option << " out of order:\n" << help;
    last = at(option);
  }
  // The declared default, not the value given before --help.
  EXPECT_NE(at("an event is right within it (default: 2)"), std::string::npos) << help;
  EXPECT_NE(at("(default: 0.05)"), std::string::npos) << help;
  // No default for an option without one.
  EXPECT_EQ(at("INI config (default"), std::string::npos) << help;
}

TEST(Help, OneOfTwoRequiredIsMarkedWithTheOther) {
  const auto app = MakeFpExtractApp();
  const std::string help = Help(*app, {});
  EXPECT_NE(help.find("(required, or instead --images)"), std::string::npos) << help;
  EXPECT_NE(help.find("(required, or instead --input (-i))"), std::string::npos) << help;
  EXPECT_LT(help.find("--images <LIST.csv>\n"), help.find("\nOptions:\n"));
  // An option whose text says where its default lives keeps that text alone.
  const auto eval = MakeFpEvalApp();
  const std::string eval_help = Help(*eval, {});
  EXPECT_EQ(eval_help.find("(default: -1)"), std::string::npos) << eval_help;
  EXPECT_NE(eval_help.find("(default: all)"), std::string::npos) << eval_help;
}

}  // namespace
}  // namespace fp
