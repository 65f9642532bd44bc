// The paper's evaluation protocol (§6; docs/design.md "Data and evaluation") for any
// place-recognition method: one reference per place, every other observation of a place with
// references is a query; a query succeeds when the best reference has its label; its rank is the
// position of the first reference with its label. Works on a dissimilarity matrix, so fingerprint
// matchers and the histogram baseline are scored the same way.
#pragma once

#include <string>
#include <vector>

namespace fp {

/// Which items are references and which are queries.
struct PlaceSplit {
  std::vector<std::size_t> references;  ///< the first item of each label, in input order
  std::vector<std::size_t> queries;     ///< every later item of a label that has several
};

/// The first item of each label is its reference; the others are queries.
PlaceSplit SplitFirstPerLabel(const std::vector<std::string>& labels);

struct RecognitionScore {
  std::size_t queries = 0;
  double success_rate = 0.0;  ///< fraction of queries whose best reference has their label
  double mean_rank = 0.0;     ///< mean 1-based rank of the right label
};

/// Scores `dissimilarity[q][r]` (query q vs reference r, lower = more alike; ties go to the
/// lower reference index, as fp::RankReferences does). Throws fp::Error on size mismatches or
/// a query whose label has no reference.
RecognitionScore ScoreRecognition(const std::vector<std::vector<double>>& dissimilarity,
                                  const std::vector<std::string>& reference_labels,
                                  const std::vector<std::string>& query_labels);

}  // namespace fp
