#include "fp/evaluation/bag_of_words.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "fp/common/error.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/evaluation/sift_descriptors.h"
#include "fp/sensors/panorama.h"
#include "fp/test/synthetic_panoramas.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

// A "place" of 128-D 8-bit descriptors: `n` near each of the given prototypes (a prototype
// p lights dimensions 8p..8p+7).
cv::Mat Place(const std::vector<int>& prototypes, int n, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat out(static_cast<int>(prototypes.size()) * n, 128, CV_8U, cv::Scalar(0));
  int row = 0;
  for (int p : prototypes) {
    for (int i = 0; i < n; ++i, ++row) {
      for (int d = 0; d < 128; ++d) {
        const double base = (d / 8 == p) ? 200.0 : 10.0;
        out.at<uchar>(row, d) = cv::saturate_cast<uchar>(base + rng.gaussian(3.0));
      }
    }
  }
  return out;
}

// One level of `words` clusters: with as many well-separated prototypes, one word each.
BagOfWordsOptions Flat(int words) {
  BagOfWordsOptions o;
  o.vocabulary.branching = words;
  o.vocabulary.depth = 1;
  return o;
}

TEST(BagOfWords, TheQueryIsClosestToThePlaceSharingItsWords) {
  // References: a = {0, 1, 7}, b = {2, 3, 7}, c = {4, 5, 7}; prototype 7 is everywhere (idf 0).
  const std::vector<cv::Mat> refs = {Place({0, 1, 7}, 20, 1), Place({2, 3, 7}, 20, 2),
                                     Place({4, 5, 7}, 20, 3)};
  const std::vector<cv::Mat> queries = {Place({2, 3, 7}, 15, 4), Place({0, 7}, 15, 5)};
  for (const BagOfWordsScore score : {BagOfWordsScore::kL1, BagOfWordsScore::kCosine}) {
    BagOfWordsOptions o = Flat(7);  // the 7 prototypes of the references
    o.score = score;
    const Ranker ranker = BagOfWordsRanker(refs, queries, {}, o);
    const QueryScores s0 = ranker(0), s1 = ranker(1);
    ASSERT_EQ(s0.costs.size(), 3u);
    EXPECT_LT(s0.costs[1], s0.costs[0]);
    EXPECT_LT(s0.costs[1], s0.costs[2]);
    EXPECT_LT(s1.costs[0], s1.costs[1]);
    EXPECT_LT(s1.costs[0], s1.costs[2]);
    // Nothing in common but the word of every place: as far as can be (cost 1 for both).
    EXPECT_NEAR(s0.costs[2], 1.0, 1e-6);
    EXPECT_TRUE(s0.headings.empty());
  }
}

TEST(BagOfWords, TfIdfVectorsAreNormalisedAndIgnoreWordsOfEveryPlace) {
  const cv::Mat a = Place({0, 7}, 20, 1), b = Place({1, 7}, 20, 2);
  cv::Mat fa, fb;
  a.convertTo(fa, CV_32F);
  b.convertTo(fb, CV_32F);
  const BagOfWordsModel model({&fa, &fb}, Flat(3));
  const std::vector<float> va = model.Vector(fa);
  double sum = 0.0;
  for (float x : va) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-6);
  // Prototype 7's words are in both places: idf log(2/2) = 0, so only prototype 0 counts and
  // a place of prototype 0 alone has the same vector.
  cv::Mat only0;
  Place({0}, 10, 9).convertTo(only0, CV_32F);
  EXPECT_NEAR(model.Cost(va, model.Vector(only0)), 0.0, 1e-6);
  EXPECT_EQ(model.Cost(va, {}), std::numeric_limits<double>::infinity());
  EXPECT_THROW(BagOfWordsModel({}, Flat(3)), Error);
}

TEST(BagOfWords, LeaveOneOutScoresTheHeldOutPlaceAsNoReference) {
  const std::vector<cv::Mat> all = {Place({0, 1}, 20, 1), Place({0, 1}, 20, 2),
                                    Place({2, 3}, 20, 3)};
  const Ranker ranker = BagOfWordsRanker(all, {all[0], all[2]}, {0, 2}, Flat(4));
  const QueryScores s0 = ranker(0);
  EXPECT_EQ(s0.costs[0], std::numeric_limits<double>::infinity());
  EXPECT_LT(s0.costs[1], s0.costs[2]);
  EXPECT_EQ(ranker(1).costs[2], std::numeric_limits<double>::infinity());
}

TEST(SiftDescriptors, ArePanoramaFeaturesAndRoundTripThroughTheSidecar) {
  const Panorama p = MakePanorama(test::BandAndPatchesPanorama(), PanoramaOptions(), "test");
  const cv::Mat sift = SiftDescriptors(p);
  ASSERT_GT(sift.rows, 0);
  EXPECT_EQ(sift.cols, 128);
  EXPECT_EQ(sift.type(), CV_8U);
  PlaceDescriptor with, without;
  with.id = "7";
  with.sift = sift;
  without.id = "8";
  const std::string path = test::TempPath("p.desc.sift.yml.gz");
  WriteSiftFile(path, {with, without});
  const auto back = ReadSiftFile(path);
  ASSERT_EQ(back.size(), 1u);  // a place without descriptors is not written
  ASSERT_EQ(back.count("7"), 1u);
  EXPECT_EQ(cv::norm(back.at("7"), sift, cv::NORM_L1), 0.0);
  EXPECT_EQ(SiftFileFor("out/p.desc"), "out/p.desc.sift.yml.gz");
  EXPECT_THROW(ReadSiftFile(test::TempPath("missing.sift.yml.gz")), Error);
}

// A photo taken at a higher resolution gives the bag of words the same descriptors: SIFT runs
// on the image shrunk to work_width, and an area shrink of a 2× pixel-doubled image is the
// image itself.
TEST(SiftDescriptors, AreThoseOfTheWorkWidthWhateverTheResolution) {
  const cv::Mat image = test::BandAndPatchesPanorama();
  cv::Mat doubled;
  cv::resize(image, doubled, cv::Size(2 * image.cols, 2 * image.rows), 0, 0, cv::INTER_NEAREST);
  SiftOptions options;
  options.work_width = image.cols;
  const cv::Mat at_width = SiftDescriptors(MakePanorama(image, PanoramaOptions(), "test"), options);
  const cv::Mat from_doubled =
      SiftDescriptors(MakePanorama(doubled, PanoramaOptions(), "test"), options);
  ASSERT_GT(at_width.rows, 0);
  ASSERT_EQ(from_doubled.rows, at_width.rows);
  EXPECT_EQ(cv::norm(from_doubled, at_width, cv::NORM_L1), 0.0);
  options.work_width = 0;  // as it comes: the doubled image's own, other keypoints
  const cv::Mat full = SiftDescriptors(MakePanorama(doubled, PanoramaOptions(), "test"), options);
  EXPECT_TRUE(full.rows != at_width.rows || cv::norm(full, at_width, cv::NORM_L1) > 0.0);
}

}  // namespace
}  // namespace fp
