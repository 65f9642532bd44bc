// Extraction on real data (label "dataset"): the SENA rawlog of Debian's mrpt-common (laser
// corners re-found between consecutive frames) and the real 360° photos of
// ../shared/datasets/panoramas (place recognition vs a naive extractor and the hue–saturation
// histogram baseline). Skipped when the data is not installed.
#include <gtest/gtest.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/system/filesystem.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "fp/common/error.h"
#include "fp/evaluation/appearance_histogram.h"
#include "fp/evaluation/recognition_protocol.h"
#include "fp/matching/matcher.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"
#include "fp/sensors/image_list.h"
#include "fp/sensors/place_extractor.h"
#include "fp/sensors/rawlog_io.h"
#include "fp/test/refound_rate.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

constexpr double kDeg = M_PI / 180.0;
const std::string kSena =
    "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
const std::string kPanoramas = std::string(FP_SHARED_DIR) + "/datasets/panoramas/labels.csv";

TEST(SenaRawlog, FingerprintsNonEmptyAndCornersReFoundBetweenConsecutiveFrames) {
  if (!mrpt::system::fileExists(kSena)) GTEST_SKIP() << kSena << " not installed";
  const auto frames = ReadRawlog(kSena);
  ASSERT_GT(frames.size(), 100u);
  const Config cfg;
  const PlaceExtractor extractor(cfg.Extraction());
  std::size_t non_empty = 0, with_corners = 0;
  std::vector<std::vector<Feature>> laser;
  for (const auto& f : frames) {
    laser.push_back(extractor.LaserFeatures(f));
    const Fingerprint fp = extractor.FromFrame(f, kSena);
    non_empty += fp.empty() ? 0 : 1;
    bool corner = false;
    for (const auto& x : laser.back()) corner |= x.symbol == 'c';
    with_corners += corner ? 1 : 0;
  }
  EXPECT_EQ(non_empty, frames.size());
  std::vector<std::optional<Pose2D>> poses;
  for (const auto& f : frames) poses.push_back(f.odometry);
  const test::RefoundFigure c = test::RefoundRate(laser, poses, 'c', true);
  const test::RefoundFigure e = test::RefoundRate(laser, poses, 'e', true);
  const std::size_t corners = c.features;
  const double corner_rate = c.rate, end_rate = e.rate;
  std::printf(
      "SENA: %zu frames, %zu with corners, %zu low-speed pairs; %zu corners, %.1f%% re-found "
      "within 3°; %zu segment ends, %.1f%% re-found\n",
      frames.size(), with_corners, c.pairs, corners, 100.0 * corner_rate, e.features,
      100.0 * end_rate);
  ASSERT_GT(corners, 50u);
  // Measured at the defaults: 225 frames, 49 low-speed pairs, 64 corners of which 75.0% are
  // re-found within 3°, 272 segment ends of which 64.3%; a regression below 65% / 55% fails.
  EXPECT_GE(corner_rate, 0.65);
  EXPECT_GE(end_rate, 0.55);
}

TEST(SenaRawlog, TruncatedCopyIsReportedAsTruncated) {
  if (!mrpt::system::fileExists(kSena)) GTEST_SKIP() << kSena << " not installed";
  const std::string path = test::TempPath("truncated.rawlog");
  {
    std::ifstream in(kSena, std::ios::binary);
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream out(path, std::ios::binary);
    out.write(content.data(), static_cast<std::streamsize>(content.size() / 2));
  }
  std::string message;
  std::size_t read = 0;
  try {
    RawlogReader reader(path);
    SensorFrame frame;
    while (reader.Next(frame)) ++read;
  } catch (const Error& e) {
    message = e.what();
  }
  mrpt::system::deleteFile(path);
  EXPECT_GT(read, 10u);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

struct Table {
  RecognitionResult naive[3], robust[3], intersection, chi2;
};

// The paper's protocol (place_recognition.h) on a dissimilarity matrix d[query][reference].
RecognitionResult ScoreMatrix(const std::vector<std::vector<double>>& d,
                              const std::vector<Fingerprint>& references,
                              const std::vector<Fingerprint>& queries) {
  return EvaluateRecognition("matrix", references, queries, [&d](std::size_t q) {
    return QueryScores{d[q], {}};
  });
}

Table EvaluatePanoramas() {
  const auto entries = ReadImageList(kPanoramas);
  std::vector<std::string> labels;
  std::vector<cv::Mat> images;
  for (const auto& e : entries) {
    labels.push_back(e.label);
    images.push_back(LoadImageFile(e.path));
  }
  // The first photo of each room is its reference, the others are queries.
  std::vector<std::size_t> reference_index, query_index;
  std::vector<Fingerprint> ref_labels, query_labels;  // labels only, for the protocol
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const bool first = std::find(labels.begin(), labels.begin() + i, labels[i]) ==
                       labels.begin() + static_cast<std::ptrdiff_t>(i);
    (first ? reference_index : query_index).push_back(i);
    Fingerprint l;
    l.label = labels[i];
    (first ? ref_labels : query_labels).push_back(l);
  }

  Table t;
  const auto run = [&](const Config& cfg, RecognitionResult* out) {
    const PlaceExtractor ex(cfg.Extraction());
    std::vector<Fingerprint> fps;
    for (const auto& im : images)
      fps.push_back(ex.FromPanorama(MakePanorama(im, cfg.panorama, "")));
    std::vector<Fingerprint> refs;
    for (auto i : reference_index) refs.push_back(fps[i]);
    int k = 0;
    for (const auto kind : AllMatcherKinds()) {
      const auto m = MakeMatcher(kind, cfg.matching);
      std::vector<std::vector<double>> d;
      for (auto q : query_index) {
        std::vector<double> row;
        for (const auto& r : refs) row.push_back(m->Cost(r, fps[q]));
        d.push_back(row);
      }
      out[k++] = ScoreMatrix(d, ref_labels, query_labels);
    }
  };
  Config robust;
  Config naive;
  naive.camera = NaiveVisionOptions();
  run(naive, t.naive);
  run(robust, t.robust);
  std::vector<cv::Mat> hist;
  for (const auto& im : images) hist.push_back(AppearanceHistogram(im));
  for (const auto dist : {HistogramDistance::kIntersection, HistogramDistance::kChiSquare}) {
    std::vector<std::vector<double>> d;
    for (auto q : query_index) {
      std::vector<double> row;
      for (auto r : reference_index) row.push_back(HistogramDissimilarity(hist[r], hist[q], dist));
      d.push_back(row);
    }
    (dist == HistogramDistance::kIntersection ? t.intersection : t.chi2) =
        ScoreMatrix(d, ref_labels, query_labels);
  }
  std::printf("Panoramas: %zu references, %zu queries\n", reference_index.size(),
              query_index.size());
  const auto kinds = AllMatcherKinds();
  for (int k = 0; k < 3; ++k) {
    const std::string name(MatcherName(kinds[k]));
    std::printf("  naive  %-30s success %.3f  mean rank %5.2f\n", name.c_str(),
                t.naive[k].success_rate, t.naive[k].mean_rank);
  }
  for (int k = 0; k < 3; ++k) {
    const std::string name(MatcherName(kinds[k]));
    std::printf("  fp     %-30s success %.3f  mean rank %5.2f\n", name.c_str(),
                t.robust[k].success_rate, t.robust[k].mean_rank);
  }
  std::printf("  histogram intersection                success %.3f  mean rank %5.2f\n",
              t.intersection.success_rate, t.intersection.mean_rank);
  std::printf("  histogram chi2                        success %.3f  mean rank %5.2f\n",
              t.chi2.success_rate, t.chi2.mean_rank);
  return t;
}

TEST(Panoramas, RobustExtractionBeatsNaiveAndTheHistogram) {
  if (!mrpt::system::fileExists(kPanoramas)) GTEST_SKIP() << kPanoramas << " not available";
  const Table t = EvaluatePanoramas();
  ASSERT_EQ(t.robust[0].queries, 19);
  // Measured at the defaults (docs/results.md "Camera features"): success 0.316 / 0.316 / 0.421 and
  // mean rank 5.95 / 5.63 / 5.37 (min_energy / global_alignment / with uncertainty); naive
  // 0.053–0.105, 10.8–13.3; histogram 0.263 (intersection) and 0.316 (χ²), 12.74.
  const double best_histogram = std::max(t.intersection.success_rate, t.chi2.success_rate);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(t.robust[k].success_rate, 0.30) << k;
    EXPECT_GT(t.robust[k].success_rate, t.naive[k].success_rate) << k;
    EXPECT_LT(t.robust[k].mean_rank, t.naive[k].mean_rank) << k;
    EXPECT_LE(t.robust[k].mean_rank, 6.5) << k;
    EXPECT_LT(t.robust[k].mean_rank, std::min(t.intersection.mean_rank, t.chi2.mean_rank)) << k;
  }
  EXPECT_GT(t.robust[2].success_rate, best_histogram);
}

TEST(Panoramas, TurningTheCameraRotatesTheFingerprint) {
  // The same photo rolled by 300 columns (the robot turned by ~105°): its fingerprint must
  // match the original better than any other photo does, at the turn's heading.
  if (!mrpt::system::fileExists(kPanoramas)) GTEST_SKIP() << kPanoramas << " not available";
  const auto entries = ReadImageList(kPanoramas);
  const Config cfg;
  const PlaceExtractor ex(cfg.Extraction());
  std::vector<Fingerprint> fps;
  for (const auto& e : entries) {
    fps.push_back(ex.FromPanorama(MakePanorama(LoadImageFile(e.path), cfg.panorama, e.path)));
  }
  const auto matcher = MakeMatcher(MatcherKind::kGlobalAlignment, cfg.matching);
  int best = 0, heading_ok = 0;
  for (std::size_t i = 0; i < entries.size(); i += 4) {
    const cv::Mat img = LoadImageFile(entries[i].path);
    cv::Mat rolled;
    cv::hconcat(img.colRange(300, img.cols), img.colRange(0, 300), rolled);
    const Fingerprint q = ex.FromPanorama(MakePanorama(rolled, cfg.panorama, "rolled"));
    const double own = matcher->Cost(fps[i], q);
    bool is_best = true;
    for (std::size_t j = 0; j < fps.size(); ++j) {
      if (j != i && matcher->Cost(fps[j], q) <= own) is_best = false;
    }
    best += is_best ? 1 : 0;
    // Rolling left by 300 columns turns the view: the query sees at bearing b what the
    // reference saw at b − 300/1024·2π (columns turn clockwise).
    const double expected = WrapBearing(-2 * M_PI * 300.0 / img.cols);
    const MatchResult m = matcher->Match(fps[i], q);
    heading_ok += AngularDistance(m.heading, expected) < 3 * kDeg ? 1 : 0;
  }
  EXPECT_EQ(best, 12);
  EXPECT_GE(heading_ok, 11);
}

TEST(Panoramas, ImageListOfTheRealPhotosGivesOneLabelledFingerprintEach) {
  if (!mrpt::system::fileExists(kPanoramas)) GTEST_SKIP() << kPanoramas << " not available";
  ExtractionStats stats;
  const auto fps = ExtractFromImageList(kPanoramas, Config(), stats);
  const auto entries = ReadImageList(kPanoramas);
  ASSERT_EQ(fps.size(), 48u);
  for (std::size_t i = 0; i < fps.size(); ++i) {
    EXPECT_EQ(fps[i].label, entries[i].label);
    EXPECT_FALSE(fps[i].empty()) << entries[i].path;
    for (const auto& f : fps[i].features) EXPECT_TRUE(f.modality() != Modality::kLaser);
  }
  // Density limits: no photo floods its fingerprint (20 edges + 10 patches + 'n').
  std::size_t most = 0;
  for (const auto& f : fps) {
    std::size_t real = 0;
    for (const auto& x : f.features) real += x.symbol != 'n' ? 1 : 0;
    most = std::max(most, real);
  }
  EXPECT_LE(most, 30u);
}

}  // namespace
}  // namespace fp
