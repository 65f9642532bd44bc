#include "fp/matching/match_report.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace fp {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Two references, one with a label much longer than the columns' headings, matched by one query.
struct Case {
  std::vector<Fingerprint> references, queries;
  std::vector<QueryRanking> rankings;
  FingerprintSources reference_sources{"refs.fp", {2, 7}};
  FingerprintSources query_sources{"queries.fp", {4}};
  Case() {
    references = {FingerprintFromSymbols("ccvvnn"), FingerprintFromSymbols("cvcvcv")};
    references[0].id = "6";
    references[0].label = "dancing_hall";
    references[1].id = "12";
    references[1].label = "the_long_corridor_of_the_second_floor";
    queries = {FingerprintFromSymbols("ccvvnn")};
    queries[0].id = "q1";
    queries[0].label = "dancing_hall";
    rankings = MatchAll(references, queries, {MatcherKind::kGlobalAlignmentWithUncertainty},
                        CostOptions());
  }
};

// The references are named by label, id and file:line; every row's cost starts in the same
// column however long the labels; the first line says p is a relative score.
TEST(MatchReport, TextNamesReferencesByLabelAndFileLineInAlignedColumns) {
  const Case c;
  const std::string text =
      FormatMatchText(c.references, c.queries, c.rankings, 0, c.reference_sources, c.query_sources);
  const std::vector<std::string> lines = Lines(text);
  ASSERT_EQ(lines.size(), 5u) << text;
  EXPECT_EQ(lines[0].rfind("p: a relative score", 0), 0u) << text;
  EXPECT_NE(lines[0].find("not the probability"), std::string::npos) << text;
  EXPECT_EQ(lines[1],
            "query q1 label dancing_hall (6 features, queries.fp:4), "
            "global_alignment_uncertainty:");
  // The heading row and the two references: the best is the same place.
  const std::string& head = lines[2];
  const std::string& first = lines[3];
  const std::string& second = lines[4];
  EXPECT_NE(first.find("dancing_hall"), std::string::npos) << text;
  EXPECT_NE(first.find("refs.fp:2"), std::string::npos) << text;
  EXPECT_NE(second.find("the_long_corridor_of_the_second_floor"), std::string::npos) << text;
  EXPECT_NE(second.find("refs.fp:7"), std::string::npos) << text;
  // Columns: each heading starts where its values do.
  for (const char* column : {"label", "id", "file:line"}) {
    const std::size_t at = head.find(std::string("  ") + column + " ") + 2;
    ASSERT_NE(at, std::string::npos + 2) << column << "\n" << text;
    EXPECT_NE(first[at], ' ') << column << "\n" << text;
    EXPECT_NE(second[at], ' ') << column << "\n" << text;
    EXPECT_EQ(first[at - 1], ' ') << column << "\n" << text;
    EXPECT_EQ(second[at - 1], ' ') << column << "\n" << text;
  }
  EXPECT_EQ(first.size(), second.size()) << text;  // numbers right-aligned to one end
  EXPECT_EQ(first.find("6 "), second.find("12")) << text;

  // Without sources: no file column, the rows still aligned.
  const std::vector<std::string> bare =
      Lines(FormatMatchText(c.references, c.queries, c.rankings, 0));
  ASSERT_EQ(bare.size(), 5u);
  EXPECT_EQ(bare[1], "query q1 label dancing_hall (6 features), global_alignment_uncertainty:");
  EXPECT_EQ(bare[2].find("file:line"), std::string::npos) << bare[2];
  EXPECT_EQ(bare[3].size(), bare[4].size());
}

// The JSON gains each query's and reference's file and line; the earlier keys stay.
TEST(MatchReport, JsonHasTheFileAndLineOfEachFingerprint) {
  const Case c;
  const std::string json =
      FormatMatchJson(c.references, c.queries, c.rankings, 0, c.reference_sources, c.query_sources);
  for (const char* key :
       {"\"query\": \"q1\"", "\"file\": \"queries.fp\"", "\"line\": 4", "\"reference\": \"12\"",
        "\"file\": \"refs.fp\"", "\"line\": 7", "\"line\": 2", "\"probability\"", "\"rotation\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  }
  EXPECT_EQ(FormatMatchJson(c.references, c.queries, c.rankings, 0).find("\"file\""),
            std::string::npos);
}

}  // namespace
}  // namespace fp
