// A visual vocabulary as DBoW2 builds one (Gálvez-López & Tardós, "Bags of binary words for
// fast place recognition in image sequences", T-RO 2012; after Nistér & Stewénius's vocabulary
// tree, CVPR 2006): hierarchical k-means, `branching` clusters per node (cv::kmeans, k-means++
// seeding) down to `depth` levels; the leaves are the words (up to branching^depth). A
// descriptor's word is found by descending the tree to the nearest centre at each level, so
// quantising costs branching·depth distances instead of one per word, which is what makes a
// vocabulary per leave-one-out query affordable. Deterministic: every node's k-means is seeded
// from `seed` and the node's index.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace fp {

/// The defaults (up to 1000 words) are the best of a few tried on real photos with the bag of
/// words (apps/fp-eval/README.md); DBoW2's branching factor.
struct VisualVocabularyOptions {
  int branching = 10;
  int depth = 3;
  int kmeans_iterations = 10;
  std::uint64_t seed = 1;
};

class VisualVocabulary {
 public:
  /// Trains on `descriptors` (rows, CV_32F). Throws fp::Error for invalid options or no data.
  VisualVocabulary(const cv::Mat& descriptors, const VisualVocabularyOptions& options);

  int Words() const { return words_; }
  /// The word (0 .. Words() − 1) of one descriptor (one CV_32F row of the training width).
  int WordOf(const float* descriptor) const;
  /// The word of every row of `descriptors` (CV_32F).
  std::vector<int> WordsOf(const cv::Mat& descriptors) const;

 private:
  struct Node {
    cv::Mat centres;            ///< one row per child
    std::vector<int> children;  ///< node index per centre
    int word = -1;              ///< leaves only
  };
  int Build(const cv::Mat& data, int level, const VisualVocabularyOptions& options);

  std::vector<Node> nodes_;
  int words_ = 0;
  int width_ = 0;
};

}  // namespace fp
