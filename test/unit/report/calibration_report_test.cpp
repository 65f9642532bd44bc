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
  EXPECT_GT(PixelsOf(img, {150, 150, 150}, 20), 300);  // the base
  EXPECT_GT(PixelsOf(img, {200, 60, 0}, 20), 300);     // the likelihood fit
  EXPECT_EQ(PixelsOf(img, {0, 120, 230}, 20), 0);      // no recognition fit given
  // Tick labels left of the chart (x < 64) and under it.
  EXPECT_GT(PixelsOf(img(cv::Rect(0, 50, 62, 250)), {0, 0, 0}, 60), 30);
  EXPECT_GT(PixelsOf(img(cv::Rect(64, 312, 400, 20)), {0, 0, 0}, 60), 30);
}

// The plot draws the fit the config holds: with a recognition fit kept over the likelihood fit,
// both are drawn and the recognition fit is the one marked written; a recognition fit that left
// the type's bounds as they were is not drawn; the base marked when nothing was kept.
TEST(CalibrationReport, PlotDrawsAndMarksTheFitTheConfigHolds) {
  TypeCalibration t;
  t.type = FeatureType::kVerticalEdge;
  t.fitted = true;
  t.before = {20.0, 60.0, 0.6, 0.99};
  t.after = {4.02, 20.24, 0.6, 0.99};
  CalibrationPlotFits kept;
  kept.recognition = UncertaintyModel();
  kept.recognition->edge = {51.47, 77.83, 0.6, 0.99};
  kept.written = kept.recognition;
  std::vector<PlottedFit> curves = PlottedFits(t, kept);
  ASSERT_EQ(curves.size(), 3u);
  EXPECT_EQ(curves[1].name, "likelihood fit");
  EXPECT_FALSE(curves[1].written);
  EXPECT_EQ(curves[2].name, "recognition fit");
  EXPECT_TRUE(curves[2].written);
  EXPECT_DOUBLE_EQ(curves[2].bounds.low_bound, 51.47);
  const std::string png = RenderCalibrationPng({t}, {}, kept);
  const cv::Mat img = cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR);
  EXPECT_GT(PixelsOf(img, {0, 120, 230}, 20), 300);  // the recognition fit's curve

  CalibrationPlotFits none;
  none.recognition = UncertaintyModel();  // the base's bounds: not moved
  none.recognition->edge = t.before;
  none.written = UncertaintyModel();
  none.written->edge = t.before;
  curves = PlottedFits(t, none);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_TRUE(curves[0].written);
  EXPECT_FALSE(curves[1].written);
}

// Why τ moved, in one line, when it moved; nothing when it stayed.
TEST(CalibrationReport, RecognitionTextSaysWhyTauMoved) {
  DiscriminativeResult r;
  r.fitted = true;
  r.before.costs.probability_temperature = 1.0;
  r.after.costs.probability_temperature = 0.004;
  r.fit_after.top1 = 0.93;
  const std::string text = FormatRecognitionText(r);
  const std::size_t at = text.find("why tau moved");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string line = text.substr(at, text.find('\n', at) - at);
  EXPECT_NE(line.find("93.0 %"), std::string::npos) << line;
  EXPECT_NE(line.find("tau fell"), std::string::npos) << line;
  r.after.costs.probability_temperature = 1.2;
  EXPECT_EQ(FormatRecognitionText(r).find("why tau moved"), std::string::npos);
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
