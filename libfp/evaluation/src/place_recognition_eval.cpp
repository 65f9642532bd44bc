#include "fp/evaluation/place_recognition_eval.h"

#include <algorithm>
#include <map>

#include "fp/common/error.h"
#include "fp/evaluation/place_recognition.h"

namespace fp {

PlaceSplit SplitFirstPerLabel(const std::vector<std::string>& labels) {
  PlaceSplit split;
  std::map<std::string, bool> has_reference;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!has_reference[labels[i]]) {
      has_reference[labels[i]] = true;
      split.references.push_back(i);
    } else {
      split.queries.push_back(i);
    }
  }
  return split;
}

RecognitionScore ScoreRecognition(const std::vector<std::vector<double>>& d,
                                  const std::vector<std::string>& reference_labels,
                                  const std::vector<std::string>& query_labels) {
  if (d.size() != query_labels.size()) throw Error("ScoreRecognition: one row per query needed");
  RecognitionScore score;
  score.queries = d.size();
  if (d.empty()) return score;
  // The protocol itself lives in place_recognition.h; this adapts a dissimilarity matrix to it.
  std::vector<Fingerprint> refs(reference_labels.size()), queries(query_labels.size());
  for (std::size_t r = 0; r < refs.size(); ++r) refs[r].label = reference_labels[r];
  for (std::size_t q = 0; q < queries.size(); ++q) {
    queries[q].label = query_labels[q];
    if (d[q].size() != reference_labels.size()) {
      throw Error("ScoreRecognition: one column per reference needed");
    }
    if (std::find(reference_labels.begin(), reference_labels.end(), query_labels[q]) ==
        reference_labels.end()) {
      throw Error("ScoreRecognition: no reference has label " + query_labels[q]);
    }
  }
  const RecognitionResult r = EvaluateRecognition("matrix", refs, queries, [&d](std::size_t q) {
    return QueryScores{d[q], {}};
  });
  score.success_rate = r.success_rate;
  score.mean_rank = r.mean_rank;
  return score;
}

}  // namespace fp
