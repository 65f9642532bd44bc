// The bag-of-visual-words baseline, as DBoW2 scores images (Gálvez-López & Tardós, T-RO 2012;
// Sivic & Zisserman's "Video Google", ICCV 2003): the SIFT descriptors of each panorama
// (sift_descriptors.h) quantised to the words of a vocabulary trained on the REFERENCES only
// (visual_vocabulary.h), weighted by tf-idf (tf = n_wd / n_d, idf = log(N / N_w) over the N
// references), normalised, and compared by DBoW2's L1 score (cost ½‖v/‖v‖₁ − w/‖w‖₁‖₁ in
// [0, 1]) or the cosine (cost 1 − v·w of L2-normalised vectors). A bag of words ignores where
// the features are, so it is rotation invariant and gives no heading.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "fp/evaluation/recognition_protocol.h"
#include "fp/evaluation/visual_vocabulary.h"

namespace fp {

enum class BagOfWordsScore { kL1, kCosine };

/// The defaults are the best of a few tried on real photos (apps/fp-eval/README.md).
struct BagOfWordsOptions {
  VisualVocabularyOptions vocabulary;
  BagOfWordsScore score = BagOfWordsScore::kL1;
};

/// A vocabulary and idf weights trained on some places' descriptors.
class BagOfWordsModel {
 public:
  /// `places`: each training place's SIFT descriptors (CV_32F rows; empty ones are skipped).
  /// Throws fp::Error when none has a descriptor.
  BagOfWordsModel(const std::vector<const cv::Mat*>& places, const BagOfWordsOptions& options);

  int Words() const { return vocabulary_.Words(); }
  /// The normalised tf-idf vector of a place's descriptors (CV_32F rows); empty when it has
  /// none.
  std::vector<float> Vector(const cv::Mat& descriptors) const;
  /// The cost between two vectors of this model (lower = more alike); +inf when either is
  /// empty.
  double Cost(const std::vector<float>& a, const std::vector<float>& b) const;

 private:
  static cv::Mat Stack(const std::vector<const cv::Mat*>& places);
  BagOfWordsOptions options_;
  VisualVocabulary vocabulary_;
  std::vector<double> idf_;
};

/// The ranker of the baseline: SIFT descriptors (CV_8U, N × 128; empty: no camera) of the
/// references and the queries. Without `held_out` one model is trained on all the references
/// (on the first query); with it (leave-one-out), query q's model is trained on every
/// reference but references[held_out[q]], so the query never shapes its own vocabulary.
Ranker BagOfWordsRanker(const std::vector<cv::Mat>& references, const std::vector<cv::Mat>& queries,
                        const std::vector<int>& held_out, const BagOfWordsOptions& options = {});

}  // namespace fp
