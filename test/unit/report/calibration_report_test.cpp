#include "fp/report/calibration_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

namespace fp {
namespace {

// Pixels within `tolerance` (per channel) of `bgr`.
int PixelsOf(const cv::Mat& img, const cv::Vec3b& bgr, int tolerance) {
  int n = 0;
  for (auto it = img.begin<cv::Vec3b>(); it != img.end<cv::Vec3b>(); ++it) {
    bool near = true;
    for (int k = 0; k < 3; ++k) near = near && std::abs((*it)[k] - bgr[k]) <= tolerance;
    n += near ? 1 : 0;
  }
  return n;
}

// The plot is not blank: per type, the histogram of the data, the re-observed shares, the
// curves before and after (colours of calibration_report.cpp), and tick labels on the axes.
TEST(CalibrationReport, PlotShowsHistogramSharesBothCurvesAndAxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(0.0, 80.0), unit(0.0, 1.0);
  std::vector<ReobservationSample> samples;
  for (int i = 0; i < 500; ++i) {
    const double v = value(rng);
    samples.push_back({FeatureType::kVerticalEdge, v, unit(rng) < 0.5 + v / 200});
  }
  TypeCalibration t;
  t.type = FeatureType::kVerticalEdge;
  t.samples = 500;
  t.fitted = true;
  t.before = {20.0, 60.0, 0.6, 0.99};
  t.after = {10.0, 50.0, 0.5, 0.9};
  const std::string png = RenderCalibrationPng({t}, samples);
  const cv::Mat img = cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_GT(PixelsOf(img, {200, 200, 200}, 0), 5000);  // histogram bars
  EXPECT_GT(PixelsOf(img, {0, 140, 0}, 0), 40);        // re-observed shares
  EXPECT_GT(PixelsOf(img, {160, 160, 160}, 20), 300);  // u before
  EXPECT_GT(PixelsOf(img, {200, 60, 0}, 20), 300);     // u fitted
  // Tick labels left of the chart (x < 64) and under it.
  EXPECT_GT(PixelsOf(img(cv::Rect(0, 50, 62, 250)), {0, 0, 0}, 60), 30);
  EXPECT_GT(PixelsOf(img(cv::Rect(64, 312, 400, 20)), {0, 0, 0}, 60), 30);
}

// The new-place fit's block: d before and after, and the scores of both parts.
TEST(CalibrationReport, JsonHasTheNewPlaceFit) {
  NewPlaceFit n;
  n.fitted = true;
  n.message = "fitted";
  n.before = 0.2;
  n.after = 0.0125;
  n.fit_before.new_places = 7;
  n.held_out_after.revisits = 3;
  n.held_out_after.mean_log_probability = -0.75;
  const std::string without = FormatCalibrationJson({});
  const std::string json = FormatCalibrationJson({}, {}, nullptr, &n);
  EXPECT_EQ(without.find("\"new_place\""), std::string::npos);
  const std::size_t at = json.find("\"new_place\"");
  ASSERT_NE(at, std::string::npos) << json;
  const std::string block = json.substr(at);
  for (const char* key :
       {"\"new_node_dissimilarity\"", "\"before\": 0.2", "\"after\": 0.0125", "\"held_out\"",
        "\"new_places\": 7", "\"revisits\": 3", "\"mean_log_probability\": -0.75", "\"new_right\"",
        "\"revisit_right\""}) {
    EXPECT_NE(block.find(key), std::string::npos) << key << " in " << block;
  }
}

// The matcher's choice: the kept candidate's name and every candidate's held-out figures, in
// JSON and text.
TEST(CalibrationReport, JsonAndTextSayWhichCandidateTheMatcherIsGiven) {
  std::vector<RecognitionCandidate> c(2);
  c[0].name = "base";
  c[0].held_out.queries = 40;
  c[0].held_out.top1 = 0.5;
  c[1].name = "recognition fit";
  c[1].held_out.queries = 40;
  c[1].held_out.top1 = 0.625;
  c[1].held_out.mean_log_probability = -1.25;
  EXPECT_EQ(FormatCalibrationJson({}).find("\"matcher\""), std::string::npos);
  const std::string json = FormatCalibrationJson({}, {}, nullptr, nullptr, &c, 1);
  const std::size_t at = json.find("\"matcher\"");
  ASSERT_NE(at, std::string::npos) << json;
  const std::string block = json.substr(at);
  for (const char* key : {"\"kept\": \"recognition fit\"", "\"name\": \"base\"", "\"top1\": 0.625",
                          "\"mean_log_probability\": -1.25", "\"queries\": 40"}) {
    EXPECT_NE(block.find(key), std::string::npos) << key << " in " << block;
  }
  const std::string text = FormatMatcherChoiceText(c, 1);
  EXPECT_EQ(text.rfind("matcher: the recognition fit (", 0), 0u) << text;
  EXPECT_NE(text.find("* recognition fit"), std::string::npos) << text;
  EXPECT_NE(text.find("top-1 62.5 %"), std::string::npos) << text;
}

}  // namespace
}  // namespace fp
