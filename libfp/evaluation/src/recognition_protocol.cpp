#include "fp/evaluation/recognition_protocol.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "fp/common/error.h"
#include "fp/matching/matcher.h"

namespace fp {

double OwnLogProbability(const std::vector<double>& costs, std::size_t own, double tau) {
  const double min_c = *std::min_element(costs.begin(), costs.end());
  double z = 0.0;
  for (double x : costs) z += std::exp(-(x - min_c) / tau);
  return -(costs[own] - min_c) / tau - std::log(z);
}

bool RankedFirst(const std::vector<double>& costs, std::size_t own) {
  const double c = costs[own];
  if (!(c < std::numeric_limits<double>::infinity())) return false;
  for (std::size_t r = 0; r < costs.size(); ++r) {
    if (r < own ? !(c < costs[r]) : !(c <= costs[r])) return false;
  }
  return true;
}

FirstPerLabelSplit SplitFirstPerLabel(const std::vector<std::string>& labels) {
  FirstPerLabelSplit split;
  std::map<std::string, int> reference_of;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].empty()) continue;
    const auto it = reference_of.find(labels[i]);
    if (it == reference_of.end()) {
      reference_of.emplace(labels[i], static_cast<int>(split.references.size()));
      split.references.push_back(i);
    } else {
      split.queries.push_back(i);
      split.own.push_back(it->second);
    }
  }
  return split;
}

namespace {

// Mean log-probability of the right reference under softmax(−cost/τ) over the references.
double MeanLogProbability(const std::vector<std::vector<double>>& costs,
                          const std::vector<int>& right, double tau) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t q = 0; q < costs.size(); ++q) {
    if (right[q] < 0) continue;
    sum += OwnLogProbability(costs[q], static_cast<std::size_t>(right[q]), tau);
    ++n;
  }
  return n ? sum / n : 0.0;
}

std::optional<double> FitTemperature(const std::vector<std::vector<double>>& costs,
                                     const std::vector<int>& right) {
  if (std::none_of(right.begin(), right.end(), [](int r) { return r >= 0; })) return std::nullopt;
  // Golden-section search for the maximum over log τ in [log 0.01, log 100]; the objective is
  // smooth and, on real data, unimodal in log τ.
  double a = std::log(0.01), b = std::log(100.0);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = MeanLogProbability(costs, right, std::exp(c));
  double fd = MeanLogProbability(costs, right, std::exp(d));
  for (int it = 0; it < 60; ++it) {
    if (fc > fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a);
      fc = MeanLogProbability(costs, right, std::exp(c));
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a);
      fd = MeanLogProbability(costs, right, std::exp(d));
    }
  }
  return std::exp(0.5 * (a + b));
}

// What the queries add up to, for the summary figures.
struct RecognitionTally {
  std::vector<int> rank_counts;                // queries per rank (ranks above nl in nl + 1)
  std::vector<std::vector<double>> all_costs;  // each query's cost per reference
  std::vector<int> right_ref;          // each query's best reference of its own label, or -1
  std::vector<double> heading_errors;  // degrees, queries ranked right with both poses known
  double rank_sum = 0.0;
  std::vector<int> references_per_label;  // by label index
  int reference_labels = 0;               // labels that have a reference (the R of "rank R + 1")
};

// Every label, references' first then queries', in order of first appearance, appended to
// `labels`; returns the index of each label in `labels`.
std::map<std::string, int> IndexLabels(const std::vector<Fingerprint>& references,
                                       const std::vector<Fingerprint>& queries,
                                       std::vector<std::string>& labels) {
  std::map<std::string, int> label_index;
  const auto index_of = [&](const std::string& label) {
    auto it = label_index.find(label);
    if (it == label_index.end()) {
      it = label_index.emplace(label, static_cast<int>(labels.size())).first;
      labels.push_back(label);
    }
  };
  for (const Fingerprint& r : references) index_of(r.label);
  for (const Fingerprint& q : queries) index_of(q.label);
  return label_index;
}

// One query's labels: the best cost per label and the reference achieving it (-1: none), and
// the labels that have one by increasing best cost (ties in label order).
struct LabelRanking {
  std::vector<double> best;
  std::vector<int> best_ref;
  std::vector<int> order;
};

LabelRanking RankLabels(const std::vector<double>& costs,
                        const std::vector<Fingerprint>& references,
                        const std::map<std::string, int>& label_index, std::size_t nl, int held) {
  LabelRanking lr{std::vector<double>(nl, std::numeric_limits<double>::infinity()),
                  std::vector<int>(nl, -1),
                  {}};
  for (std::size_t r = 0; r < references.size(); ++r) {
    if (static_cast<int>(r) == held) continue;
    const int l = label_index.at(references[r].label);
    if (costs[r] < lr.best[static_cast<std::size_t>(l)]) {
      lr.best[static_cast<std::size_t>(l)] = costs[r];
      lr.best_ref[static_cast<std::size_t>(l)] = static_cast<int>(r);
    }
  }
  for (std::size_t l = 0; l < nl; ++l) {
    if (lr.best_ref[l] >= 0) lr.order.push_back(static_cast<int>(l));
  }
  std::stable_sort(lr.order.begin(), lr.order.end(), [&](int a, int b) {
    return lr.best[static_cast<std::size_t>(a)] < lr.best[static_cast<std::size_t>(b)];
  });
  return lr;
}

// Ranks the true label of `query` by its scores `s` over the references but `held` (-1: none);
// records the rank and the confusion in `res`, the rest in `t`.
void TallyQuery(const Fingerprint& query, QueryScores s, const std::vector<Fingerprint>& references,
                int held, const std::map<std::string, int>& label_index, RecognitionResult& res,
                RecognitionTally& t) {
  const std::size_t nl = res.labels.size();
  const LabelRanking lr = RankLabels(s.costs, references, label_index, nl, held);
  const std::vector<int>& order = lr.order;
  const int truth = label_index.at(query.label);
  const auto pos = std::find(order.begin(), order.end(), truth);
  // A label not ranked (no reference of it, or none that scored finitely) comes after all the
  // reference labels (those of the held-out reference only when another reference has it).
  int reference_labels = t.reference_labels;
  if (held >= 0) {
    const int l = label_index.at(references[static_cast<std::size_t>(held)].label);
    if (t.references_per_label[static_cast<std::size_t>(l)] == 1) --reference_labels;
    // The held-out reference is none for this query: no probability mass for the fit either.
    s.costs[static_cast<std::size_t>(held)] = std::numeric_limits<double>::infinity();
  }
  const int rank =
      pos == order.end() ? reference_labels + 1 : static_cast<int>(pos - order.begin()) + 1;
  res.ranks.push_back(rank);
  t.rank_sum += rank;
  ++t.rank_counts[static_cast<std::size_t>(std::min<int>(rank, static_cast<int>(nl) + 1))];
  // A query that no reference scores finitely (e.g. a baseline without that sensor) predicts
  // no label: it is wrong, and no cell of the confusion matrix counts it.
  if (!order.empty()) {
    ++res.confusion[static_cast<std::size_t>(truth)][static_cast<std::size_t>(order.front())];
  }
  res.top_labels.push_back(order.empty() ? std::string()
                                         : res.labels[static_cast<std::size_t>(order.front())]);
  const int right = lr.best_ref[static_cast<std::size_t>(truth)];
  t.all_costs.push_back(std::move(s.costs));
  t.right_ref.push_back(right);
  if (rank == 1) {
    ++res.right;
    const Fingerprint& ref = references[static_cast<std::size_t>(right)];
    if (!s.headings.empty() && ref.pose && query.pose) {
      const double truth_heading = query.pose->phi - ref.pose->phi;
      const double h = s.headings[static_cast<std::size_t>(right)];
      t.heading_errors.push_back(AngularDistance(h, truth_heading) * 180.0 / M_PI);
    }
  }
}

// The summary figures of `res` from the tally of every query.
void Summarise(RecognitionTally& t, RecognitionResult& res) {
  const std::size_t nl = res.labels.size();
  if (res.queries > 0) {
    res.success_rate = static_cast<double>(res.right) / res.queries;
    res.mean_rank = t.rank_sum / res.queries;
    int cumulative = 0;
    for (std::size_t k = 1; k <= nl; ++k) {
      cumulative += t.rank_counts[k];
      res.recall_at.push_back(static_cast<double>(cumulative) / res.queries);
    }
  }
  std::vector<double>& heading_errors = t.heading_errors;
  res.heading_samples = static_cast<int>(heading_errors.size());
  if (!heading_errors.empty()) {
    double sum = 0.0;
    for (double e : heading_errors) sum += e;
    res.heading_error_mean_deg = sum / heading_errors.size();
    std::sort(heading_errors.begin(), heading_errors.end());
    res.heading_error_median_deg = heading_errors[heading_errors.size() / 2];
  }
  res.fitted_temperature = FitTemperature(t.all_costs, t.right_ref);
}

}  // namespace

RecognitionResult EvaluateRecognition(const std::string& name,
                                      const std::vector<Fingerprint>& references,
                                      const std::vector<Fingerprint>& queries, const Ranker& ranker,
                                      const std::vector<int>& held_out) {
  RecognitionResult res;
  res.name = name;
  res.queries = static_cast<int>(queries.size());
  res.references = static_cast<int>(references.size());
  if (references.empty()) throw Error("place recognition: no references");
  if (!held_out.empty() && held_out.size() != queries.size())
    throw Error("place recognition: held-out list size mismatch");
  const std::map<std::string, int> label_index = IndexLabels(references, queries, res.labels);
  const std::size_t nl = res.labels.size();
  res.confusion.assign(nl, std::vector<int>(nl, 0));
  RecognitionTally tally;
  tally.rank_counts.assign(nl + 2, 0);
  tally.references_per_label.assign(nl, 0);
  for (const Fingerprint& r : references) {
    if (tally.references_per_label[static_cast<std::size_t>(label_index.at(r.label))]++ == 0)
      ++tally.reference_labels;
  }
  for (std::size_t q = 0; q < queries.size(); ++q) {
    QueryScores s = ranker(q);
    if (s.costs.size() != references.size()) throw Error("place recognition: ranker size mismatch");
    const int held = held_out.empty() ? -1 : held_out[q];
    TallyQuery(queries[q], std::move(s), references, held, label_index, res, tally);
  }
  Summarise(tally, res);
  return res;
}

}  // namespace fp
