// The option scheme of the six tools (docs/tools.md "Option letters"): every short letter a
// tool's --help lists is the table's letter, with the table's long option, in exactly the tools
// the table names; the letters that meant something else before are exit status 2 with one
// line that gives the new spelling.

// GCC 12 with ASan reports -Wmaybe-uninitialized inside libstdc++'s std::regex (its NFA states'
// std::function, inlined from <regex>): a false positive of the standard library's own code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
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

using test::Launch;

const std::vector<std::pair<std::string, std::function<std::unique_ptr<App>()>>>& Tools() {
  static const std::vector<std::pair<std::string, std::function<std::unique_ptr<App>()>>> tools = {
      {"topo-slam", MakeTopoSlamApp},   {"fp-simulate", MakeFpSimulateApp},
      {"fp-extract", MakeFpExtractApp}, {"fp-match", MakeFpMatchApp},
      {"fp-eval", MakeFpEvalApp},       {"fp-calibrate", MakeFpCalibrateApp}};
  return tools;
}

// One letter of the scheme: its long option and the tools that have it.
struct Letter {
  std::string long_name;
  std::set<std::string> tools;
};

// The letters a tool's --help lists (TCLAP's "-i <IN>,  --input <IN>" and "-h,  --help"
// lines), each with its long option.
std::map<char, std::string> HelpLetters(App& app) {
  testing::internal::CaptureStdout();
  const int status = Launch(app, {"--help"}).status;
  const std::string help = testing::internal::GetCapturedStdout();
  EXPECT_EQ(status, kExitOk) << app.name();
  std::map<char, std::string> letters;
  const std::regex line(R"(^\s+-([A-Za-z0-9])(?: <[^>]*>)?,\s+--([A-Za-z0-9-]+))");
  std::istringstream in(help);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_search(l, m, line)) letters[m[1].str()[0]] = m[2].str();
  }
  return letters;
}

// The table under "### Option letters" in docs/tools.md: | `-i` | `--input` | meaning | tools |.
std::map<char, Letter> ReadmeScheme() {
  std::ifstream readme(test::SourceDir() + "/docs/tools.md");
  std::map<char, Letter> scheme;
  bool in_section = false;
  const std::regex row(R"(^\| `-([A-Za-z0-9])` \| `--([A-Za-z0-9-]+)` \|[^|]*\| ([^|]*) \|$)");
  for (std::string l; std::getline(readme, l);) {
    if (l.rfind("### ", 0) == 0) in_section = l == "### Option letters";
    std::smatch m;
    if (!in_section || !std::regex_match(l, m, row)) continue;
    Letter& letter = scheme[m[1].str()[0]];
    letter.long_name = m[2].str();
    std::istringstream tools(m[3].str());
    for (std::string t; std::getline(tools, t, ',');) {
      t.erase(0, t.find_first_not_of(' '));
      t.erase(t.find_last_not_of(' ') + 1);
      letter.tools.insert(t);
    }
  }
  return scheme;
}

TEST(OptionLetters, EveryToolsHelpMatchesTheReadmeScheme) {
  const std::map<char, Letter> scheme = ReadmeScheme();
  ASSERT_GE(scheme.size(), 10u) << "docs/tools.md: the \"Option letters\" table was not found";
  std::map<char, Letter> seen;
  for (const auto& [name, make] : Tools()) {
    const auto app = make();
    for (const auto& [letter, long_name] : HelpLetters(*app)) {
      Letter& s = seen[letter];
      s.tools.insert(name);
      const auto it = scheme.find(letter);
      ASSERT_NE(it, scheme.end()) << name << ": -" << letter << " (--" << long_name
                                  << ") is not in docs/tools.md \"Option letters\"";
      EXPECT_EQ(long_name, it->second.long_name)
          << name << ": -" << letter << " is --" << long_name << ", docs/tools.md says --"
          << it->second.long_name;
    }
  }
  for (const auto& [letter, s] : scheme) {
    const auto it = seen.find(letter);
    const std::set<std::string> tools =
        it == seen.end() ? std::set<std::string>() : it->second.tools;
    EXPECT_EQ(tools, s.tools) << "-" << letter << ": the tools whose --help lists it differ from "
                              << "docs/tools.md's";
  }
}

// The old spellings: exit 2 before anything is read, one line that says the new spelling.
TEST(OptionLetters, ALetterThatChangedMeaningIsExitTwoWithTheNewSpelling) {
  struct Old {
    std::function<std::unique_ptr<App>()> make;
    std::vector<std::string> args;
    std::string hint;
  };
  const std::vector<Old> olds = {
      {MakeTopoSlamApp, {"-i", "r.rawlog", "-o", "out"}, "-d, --out-dir"},
      {MakeTopoSlamApp, {"-i", "r.rawlog", "-d", "out", "-q"}, "--quiet"},
      {MakeFpSimulateApp, {"-f", "p.png", "-o", "x.rawlog", "-t", "x.truth"}, "--truth-out"},
      {MakeFpSimulateApp, {"-f", "p.png", "-m", "path", "-o", "x.rawlog"}, "-w, --mode"},
      {MakeFpEvalApp, {"-i", "l.fp", "-d", "l.desc"}, "--descriptors"},
      // After --help too: an old spelling is never taken for anything.
      {MakeTopoSlamApp, {"-o", "out", "--help"}, "-d, --out-dir"},
  };
  for (const Old& old : olds) {
    const auto app = old.make();
    const test::LaunchOutcome o = Launch(*app, old.args);
    EXPECT_EQ(o.status, kExitUsage) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_EQ(o.err.rfind(app->name() + ": -", 0), 0u) << o.err;
    EXPECT_NE(o.err.find(old.hint), std::string::npos) << o.err;
  }
}

// fp-simulate's --truth (now --truth-out) and fp-match's --matcher (now --matchers) still parse:
// the run gets as far as its first input, which is missing.
TEST(OptionLetters, RenamedLongOptionsKeepWorking) {
  const test::LaunchOutcome sim = Launch(
      *MakeFpSimulateApp(), {"-f", "no_such_plan.png", "-o", "x.rawlog", "--truth", "x.truth"});
  EXPECT_EQ(sim.status, kExitFailure) << sim.err;
  EXPECT_NE(sim.err.find("no_such_plan.png"), std::string::npos) << sim.err;
  const test::LaunchOutcome match =
      Launch(*MakeFpMatchApp(), {"-r", "no_such.fp", "-q", "q.fp", "--matcher", "min_energy"});
  EXPECT_EQ(match.status, kExitFailure) << match.err;
  EXPECT_NE(match.err.find("no_such.fp"), std::string::npos) << match.err;
}

}  // namespace
}  // namespace fp
