// Editing an INI text in place (fp/common/ini_edit.h): only the values of the given keys change.
#include "fp/common/ini_edit.h"

#include <gtest/gtest.h>

namespace fp {
namespace {

const char* const kBase =
    "# A user's config: this comment must survive.\n"
    "[uncertainty]\n"
    "; the edges\n"
    "edge_low_bound = 20\n"
    "  edge_high_bound=60\n"
    "\n"
    "[matching]\n"
    "# why 0.6: see the design notes\n"
    "occlusion_cost = 0.6\n";

TEST(IniEdit, ReplacesOnlyTheGivenValuesAndKeepsEveryOtherLine) {
  const std::string out = ApplyIniSettings(
      kBase, {{"uncertainty", "edge_low_bound", "12.5"}, {"uncertainty", "edge_high_bound", "40"}});
  EXPECT_EQ(out,
            "# A user's config: this comment must survive.\n"
            "[uncertainty]\n"
            "; the edges\n"
            "edge_low_bound = 12.5\n"
            "  edge_high_bound = 40\n"
            "\n"
            "[matching]\n"
            "# why 0.6: see the design notes\n"
            "occlusion_cost = 0.6\n");
}

TEST(IniEdit, AKeyNotPresentIsAddedInItsSectionAndANewSectionAtTheEnd) {
  const std::string out = ApplyIniSettings(kBase, {{"uncertainty", "hue_min", "0.5"},
                                                   {"matching", "probability_temperature", "0.7"},
                                                   {"mapping", "new_node_dissimilarity", "3"}});
  EXPECT_EQ(out,
            "# A user's config: this comment must survive.\n"
            "[uncertainty]\n"
            "; the edges\n"
            "edge_low_bound = 20\n"
            "  edge_high_bound=60\n"
            "hue_min = 0.5\n"
            "\n"
            "[matching]\n"
            "# why 0.6: see the design notes\n"
            "occlusion_cost = 0.6\n"
            "probability_temperature = 0.7\n"
            "\n"
            "[mapping]\n"
            "new_node_dissimilarity = 3\n");
}

TEST(IniEdit, KeysAreMatchedInTheirOwnSectionOnlyAndCommentsAreNotKeys) {
  const std::string base =
      "[a]\n"
      "# x = 1 (a comment that looks like a key)\n"
      "x = 1\n"
      "[b]\n"
      "x = 2\r\n"
      "[a]\n"
      "x = 3";
  EXPECT_EQ(ApplyIniSettings(base, {{"b", "x", "9"}}),
            "[a]\n# x = 1 (a comment that looks like a key)\nx = 1\n[b]\nx = 9\r\n[a]\nx = 3");
  // Every occurrence of a repeated section is set (MRPT merges them).
  EXPECT_EQ(ApplyIniSettings(base, {{"a", "x", "7"}}),
            "[a]\n# x = 1 (a comment that looks like a key)\nx = 7\n[b]\nx = 2\r\n[a]\nx = 7");
  EXPECT_EQ(ApplyIniSettings("", {{"s", "k", "v"}}), "[s]\nk = v\n");
}

TEST(IniEdit, CommentBlockMakesEveryLineAComment) {
  EXPECT_EQ(IniCommentBlock({"fitted by fp-calibrate", "two\nlines"}),
            "# fitted by fp-calibrate\n# two\n# lines\n");
}

}  // namespace
}  // namespace fp
