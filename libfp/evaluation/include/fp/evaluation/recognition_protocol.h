// The place-recognition protocol of paper §6 (Table 1): labelled reference fingerprints (one
// per room in the paper) and labelled queries; each query is ranked against the references.
//  - The labels are ranked by their best reference's cost (lower first; ties: first seen).
//  - A query is right when the top label is its own; its rank is the position of its own
//    label (1 = right). A query whose label is not ranked (no reference has it, or none of
//    them scored finitely) is wrong, with rank R + 1 (R = labels of the references), and
//    predicts no label.
//  - success rate = right / queries; mean rank; recall@k = share of queries with rank <= k;
//    confusion[true label][predicted label] counts.
//  - heading error: for right queries whose fingerprint and best reference both carry a pose,
//    the angle between the ranker's heading and the true one (query phi − reference phi).
//  - fitted τ: the temperature of exp(−cost/τ) that maximises the mean log-probability of the
//    right reference normalised over all references (OwnLogProbability; golden-section search
//    on log τ), i.e. the calibration of the cost → probability mapping on these data.
// Any ranker plugs in (rankers.h): the three matchers, or a peer baseline that scores references
// (colour and range histograms, Fourier signature, bag of words). Which fingerprints are
// references and queries is recognition_sets.h; fp-calibrate's fit (calibration/
// discriminative_fit.h) scores its parameters by the same split and the same log-probability.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fp/model/fingerprint.h"

namespace fp {

/// Costs of one query against every reference (lower = more alike) and, optionally, the
/// heading estimate per reference (radians).
struct QueryScores {
  std::vector<double> costs;
  std::vector<double> headings;  // empty when the ranker has no heading
};

/// Scores query `q` (index into the query list) against all references.
using Ranker = std::function<QueryScores(std::size_t q)>;

struct RecognitionResult {
  std::string name;
  int queries = 0;
  int references = 0;
  int right = 0;
  double success_rate = 0.0;
  double mean_rank = 0.0;
  std::vector<double> recall_at;  ///< recall_at[k-1] = recall@k, k = 1..labels
  std::vector<std::string> labels;
  std::vector<std::vector<int>> confusion;  ///< [true][predicted], indices into labels
  int heading_samples = 0;
  double heading_error_mean_deg = 0.0;
  double heading_error_median_deg = 0.0;
  std::optional<double> fitted_temperature;
  std::vector<int> ranks;  ///< per query
  /// Per query: the label ranked first, empty when no reference scored finitely (added with
  /// fp-eval --per-query).
  std::vector<std::string> top_labels;
};

/// Runs the protocol for one ranker. `held_out`, when not empty, gives per query the index of
/// a reference that is not one for that query (leave-one-out: the query itself; -1: none); its
/// cost is ignored and its label only counts in R when another reference has it.
RecognitionResult EvaluateRecognition(const std::string& name,
                                      const std::vector<Fingerprint>& references,
                                      const std::vector<Fingerprint>& queries, const Ranker& ranker,
                                      const std::vector<int>& held_out = {});

/// The paper's split of labelled items (in order): the first item of each label is its
/// reference, every later one a query; items with an empty label are neither.
struct FirstPerLabelSplit {
  std::vector<std::size_t> references;  ///< item indices, in order
  std::vector<std::size_t> queries;     ///< item indices, in order
  std::vector<int> own;                 ///< per query: the index in `references` of its label's
};
FirstPerLabelSplit SplitFirstPerLabel(const std::vector<std::string>& labels);

/// Whether reference `own` ranks first for a query whose `costs` are over references of one label
/// each, in their labels' order — the rule EvaluateRecognition ranks labels by: its cost is
/// finite, below every earlier reference's and at most every later one's (ties: first seen).
bool RankedFirst(const std::vector<double>& costs, std::size_t own);

/// log P(reference `own` | query) under softmax(−cost/τ) over the references' `costs`, shifted by
/// the smallest cost for range: −(c_own − c_min)/τ − log Σ_r exp(−(c_r − c_min)/τ). `costs[own]`
/// must be finite.
double OwnLogProbability(const std::vector<double>& costs, std::size_t own, double tau);

}  // namespace fp
