// fp-eval's output: the paper-like text table and the JSON report of the protocol's results
// (recognition_protocol.h; schema in apps/fp-eval/README.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fp/evaluation/recognition_protocol.h"
#include "fp/evaluation/recognition_sets.h"

namespace fp {

/// The paper-like text table (one row per result) and the JSON report (schema in README);
/// `protocol` (kFirstPerLabel, kLeaveOneOut or kGivenSets) is the report's "protocol" key, the
/// matchers' known-heading window (degrees; MatcherRanker) its "heading_window_deg" (null: the
/// heading unknown, all rotations), `recommended` the name of the row to trust
/// (recommended_recogniser.h) its "recommended" (null: that row was not run). With `queries`
/// (the queries the rows were scored on, in order) every row also gets "per_query": per query
/// its id, label, top label and rank.
std::string FormatRecognitionTable(const std::vector<RecognitionResult>& results);
std::string FormatRecognitionJson(const std::vector<RecognitionResult>& matchers,
                                  const std::vector<RecognitionResult>& baselines,
                                  const std::string& protocol = kFirstPerLabel,
                                  std::optional<double> heading_window_deg = std::nullopt,
                                  std::optional<std::string> recommended = std::nullopt,
                                  const std::vector<Fingerprint>* queries = nullptr);

/// One row's results query by query (fp-eval --per-query): a line per query with its id, its
/// label, the label ranked first ("-" when none) and the rank of its own label.
std::string FormatPerQuery(const RecognitionResult& row, const std::vector<Fingerprint>& queries);

}  // namespace fp
