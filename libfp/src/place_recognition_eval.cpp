#include "fp/place_recognition_eval.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "fp/error.h"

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
  double successes = 0.0, ranks = 0.0;
  for (std::size_t q = 0; q < d.size(); ++q) {
    if (d[q].size() != reference_labels.size()) {
      throw Error("ScoreRecognition: one column per reference needed");
    }
    std::vector<std::size_t> order(reference_labels.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return d[q][a] < d[q][b]; });
    std::size_t rank = 0;
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (reference_labels[order[k]] == query_labels[q]) {
        rank = k + 1;
        break;
      }
    }
    if (rank == 0) throw Error("ScoreRecognition: no reference has label " + query_labels[q]);
    successes += rank == 1 ? 1.0 : 0.0;
    ranks += static_cast<double>(rank);
  }
  score.success_rate = successes / static_cast<double>(d.size());
  score.mean_rank = ranks / static_cast<double>(d.size());
  return score;
}

}  // namespace fp
