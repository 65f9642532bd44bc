#include "fp/evaluation/visual_vocabulary.h"

#include <limits>

#include "fp/common/error.h"

namespace fp {

VisualVocabulary::VisualVocabulary(const cv::Mat& descriptors,
                                   const VisualVocabularyOptions& options) {
  if (options.branching < 2 || options.depth < 1 || options.kmeans_iterations < 1)
    throw Error("visual vocabulary: needs branching >= 2, depth >= 1, iterations >= 1");
  if (descriptors.empty() || descriptors.type() != CV_32F)
    throw Error("visual vocabulary: no CV_32F training descriptors");
  width_ = descriptors.cols;
  Build(descriptors, 0, options);
}

int VisualVocabulary::Build(const cv::Mat& data, int level,
                            const VisualVocabularyOptions& options) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  // A leaf at the last level, or when the node has no more descriptors than clusters (as
  // DBoW2: each of them would be its own cluster; one word is as informative and stabler).
  if (level == options.depth || data.rows <= options.branching) {
    nodes_[static_cast<std::size_t>(index)].word = words_++;
    return index;
  }
  cv::Mat labels, centres;
  cv::theRNG().state = options.seed * 1000003ULL + static_cast<std::uint64_t>(index) + 1;
  cv::kmeans(data, options.branching, labels,
             cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS,
                              options.kmeans_iterations, 1e-3),
             1, cv::KMEANS_PP_CENTERS, centres);
  std::vector<std::vector<int>> members(static_cast<std::size_t>(options.branching));
  for (int i = 0; i < data.rows; ++i)
    members[static_cast<std::size_t>(labels.at<int>(i))].push_back(i);
  cv::Mat kept_centres;
  std::vector<int> children;
  for (int c = 0; c < options.branching; ++c) {
    const auto& m = members[static_cast<std::size_t>(c)];
    if (m.empty()) continue;  // an empty cluster is no word
    cv::Mat subset(static_cast<int>(m.size()), data.cols, CV_32F);
    for (std::size_t i = 0; i < m.size(); ++i)
      data.row(m[i]).copyTo(subset.row(static_cast<int>(i)));
    kept_centres.push_back(centres.row(c));
    children.push_back(Build(subset, level + 1, options));
  }
  nodes_[static_cast<std::size_t>(index)].centres = kept_centres;
  nodes_[static_cast<std::size_t>(index)].children = std::move(children);
  return index;
}

int VisualVocabulary::WordOf(const float* descriptor) const {
  int node = 0;
  while (nodes_[static_cast<std::size_t>(node)].word < 0) {
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    int best = 0;
    float best_distance = std::numeric_limits<float>::infinity();
    for (int c = 0; c < n.centres.rows; ++c) {
      // A plain loop the compiler vectorises: cv::norm on 1-row headers costs more in call
      // overhead than the 128 products themselves, and this runs millions of times.
      const float* centre = n.centres.ptr<float>(c);
      float dist = 0.0f;
      for (int i = 0; i < width_; ++i) {
        const float d = descriptor[i] - centre[i];
        dist += d * d;
      }
      if (dist < best_distance) best_distance = dist, best = c;
    }
    node = n.children[static_cast<std::size_t>(best)];
  }
  return nodes_[static_cast<std::size_t>(node)].word;
}

std::vector<int> VisualVocabulary::WordsOf(const cv::Mat& descriptors) const {
  if (!descriptors.empty() && (descriptors.type() != CV_32F || descriptors.cols != width_))
    throw Error("visual vocabulary: descriptors of another type or width");
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(descriptors.rows));
  for (int i = 0; i < descriptors.rows; ++i) out.push_back(WordOf(descriptors.ptr<float>(i)));
  return out;
}

}  // namespace fp
