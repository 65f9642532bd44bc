#include "fp/evaluation/visual_vocabulary.h"

#include <gtest/gtest.h>

#include <set>

#include "fp/common/error.h"

namespace fp {
namespace {

// `per` points around each of `centres` random centres in [0, 1000]^8 (seeded), with a noise
// of 1: far apart compared to their spread.
cv::Mat Clusters(int centres, int per, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat out(centres * per, 8, CV_32F);
  for (int c = 0; c < centres; ++c) {
    cv::Mat centre(1, 8, CV_32F);
    rng.fill(centre, cv::RNG::UNIFORM, 0.0, 1000.0);
    for (int i = 0; i < per; ++i) {
      for (int d = 0; d < 8; ++d)
        out.at<float>(c * per + i, d) =
            centre.at<float>(0, d) + static_cast<float>(rng.gaussian(1.0));
    }
  }
  return out;
}

TEST(VisualVocabulary, SeparatedClustersGetOneWordEach) {
  const cv::Mat data = Clusters(4, 50, 7);
  VisualVocabularyOptions o;
  o.branching = 4;
  o.depth = 1;
  const VisualVocabulary v(data, o);
  EXPECT_EQ(v.Words(), 4);
  const std::vector<int> words = v.WordsOf(data);
  // The same cluster ↔ the same word, and four distinct words.
  std::set<int> distinct;
  for (std::size_t i = 0; i < words.size(); ++i) {
    EXPECT_EQ(words[i], words[(i / 50) * 50]) << i;
    distinct.insert(words[i]);
  }
  EXPECT_EQ(distinct.size(), 4u);
}

TEST(VisualVocabulary, ATreeHasUpToBranchingToTheDepthWordsAndIsDeterministic) {
  const cv::Mat data = Clusters(16, 40, 3);
  VisualVocabularyOptions o;
  o.branching = 4;
  o.depth = 2;
  const VisualVocabulary a(data, o), b(data, o);
  EXPECT_GT(a.Words(), 4);
  EXPECT_LE(a.Words(), 16);
  EXPECT_EQ(a.WordsOf(data), b.WordsOf(data));
}

TEST(VisualVocabulary, InvalidInputIsAnError) {
  VisualVocabularyOptions o;
  o.branching = 1;
  EXPECT_THROW(VisualVocabulary(Clusters(2, 5, 1), o), Error);
  EXPECT_THROW(VisualVocabulary(cv::Mat(), VisualVocabularyOptions()), Error);
  const VisualVocabulary v(Clusters(2, 20, 1), VisualVocabularyOptions());
  EXPECT_THROW(v.WordsOf(cv::Mat(3, 5, CV_32F, cv::Scalar(0))), Error);
}

}  // namespace
}  // namespace fp
