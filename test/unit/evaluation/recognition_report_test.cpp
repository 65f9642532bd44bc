#include "fp/evaluation/recognition_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fp {
namespace {

TEST(PlaceRecognition, TheJsonReportNamesItsProtocol) {
  RecognitionResult r;
  r.name = "m";
  const std::string json = FormatRecognitionJson({r}, {}, kLeaveOneOut);
  EXPECT_NE(json.find("\"protocol\""), std::string::npos);
  EXPECT_NE(json.find("leave-one-out"), std::string::npos);
  EXPECT_NE(json.find("\"heading_window_deg\": null"), std::string::npos) << json;
  EXPECT_NE(FormatRecognitionJson({r}, {}, kFirstPerLabel, 15.0).find("\"heading_window_deg\": 15"),
            std::string::npos);
}

// fp-eval --per-query: every query's id, label, top label and rank, in the text and, for every
// row, in the JSON; the JSON names the recommended row, or null when it was not run.
TEST(PlaceRecognition, ThePerQueryResultsAndTheRecommendedRowAreReported) {
  Fingerprint a, b;
  a.id = "q7";
  a.label = "kitchen";
  b.id = "q9";
  b.label = "hall";
  RecognitionResult r;
  r.name = "m";
  r.ranks = {1, 3};
  r.top_labels = {"kitchen", ""};
  const std::string text = FormatPerQuery(r, {a, b});
  EXPECT_NE(text.find("per query, m:"), std::string::npos) << text;
  EXPECT_NE(text.find("q7     kitchen  kitchen    1"), std::string::npos) << text;
  EXPECT_NE(text.find("q9     hall     -          3"), std::string::npos) << text;
  const std::vector<Fingerprint> queries = {a, b};
  const std::string json =
      FormatRecognitionJson({r}, {}, kLeaveOneOut, std::nullopt, std::string("m"), &queries);
  EXPECT_NE(json.find("\"recommended\": \"m\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"per_query\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"query\": \"q9\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"top_label\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"rank\": 3"), std::string::npos) << json;
  const std::string plain = FormatRecognitionJson({r}, {}, kLeaveOneOut);
  EXPECT_NE(plain.find("\"recommended\": null"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("per_query"), std::string::npos) << "only when asked for";
}

}  // namespace
}  // namespace fp
