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

}  // namespace
}  // namespace fp
