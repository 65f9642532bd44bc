#include "fp/evaluation/place_recognition.h"

#include <mrpt/system/filesystem.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>

#include "fp/common/error.h"
#include "fp/common/json_writer.h"
#include "fp/evaluation/bag_of_words.h"
#include "fp/evaluation/fourier_signature.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/evaluation/sift_descriptors.h"
#include "fp/matching/heading_window.h"
#include "fp/model/fingerprint_io.h"

namespace fp {
namespace {

// Mean log-probability of the right reference under softmax(−cost/τ) over the references.
double MeanLogProbability(const std::vector<std::vector<double>>& costs,
                          const std::vector<int>& right, double tau) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t q = 0; q < costs.size(); ++q) {
    if (right[q] < 0) continue;
    const auto& c = costs[q];
    const double min_c = *std::min_element(c.begin(), c.end());
    double z = 0.0;
    for (double x : c) z += std::exp(-(x - min_c) / tau);
    sum += -(c[static_cast<std::size_t>(right[q])] - min_c) / tau - std::log(z);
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

}  // namespace

Ranker MatcherRanker(const Matcher& matcher, const std::vector<Fingerprint>& references,
                     const std::vector<Fingerprint>& queries,
                     std::optional<double> heading_window) {
  if (heading_window) {
    for (const auto* set : {&references, &queries}) {
      for (const Fingerprint& f : *set) {
        if (!f.pose) {
          throw Error("a known heading needs every fingerprint's pose; '" + f.id + "' (label '" +
                      f.label + "') has none");
        }
      }
    }
    return [&matcher, &references, &queries, window = *heading_window](std::size_t q) {
      QueryScores s;
      for (const Fingerprint& r : references) {
        const MatchResult m =
            MatchWithinHeading(matcher, r, queries[q], queries[q].pose->phi - r.pose->phi, window);
        s.costs.push_back(m.cost);
        s.headings.push_back(m.heading);
      }
      return s;
    };
  }
  // RankReferences gives each reference's MatchResult, through the fast exact engine for global
  // alignment; the protocol wants them in reference order.
  return [&matcher, &references, &queries](std::size_t q) {
    QueryScores s;
    s.costs.resize(references.size());
    s.headings.resize(references.size());
    for (const RankedReference& r : RankReferences(matcher, references, queries[q], 1.0)) {
      s.costs[r.index] = r.match.cost;
      s.headings[r.index] = r.match.heading;
    }
    return s;
  };
}

Ranker DescriptorRanker(const std::vector<std::vector<float>>& references,
                        const std::vector<std::vector<float>>& queries) {
  return [&references, &queries](std::size_t q) {
    QueryScores s;
    for (const auto& r : references) s.costs.push_back(DescriptorDistance(r, queries[q]));
    return s;
  };
}

Ranker Memoised(Ranker ranker) {
  auto scores = std::make_shared<std::map<std::size_t, QueryScores>>();
  return [ranker = std::move(ranker), scores](std::size_t q) {
    auto it = scores->find(q);
    if (it == scores->end()) it = scores->emplace(q, ranker(q)).first;
    return it->second;
  };
}

namespace {

// The median of the finite costs but the held-out one; 0 when there are none.
double MedianCost(const std::vector<double>& costs, int held) {
  std::vector<double> finite;
  for (std::size_t r = 0; r < costs.size(); ++r) {
    if (static_cast<int>(r) != held && std::isfinite(costs[r])) finite.push_back(costs[r]);
  }
  if (finite.empty()) return 0.0;
  const auto mid = finite.begin() + static_cast<std::ptrdiff_t>(finite.size() / 2);
  std::nth_element(finite.begin(), mid, finite.end());
  return *mid;
}

}  // namespace

Ranker FusedRanker(Ranker order, Ranker appearance, double weight, std::vector<int> held_out) {
  if (!(weight >= 0.0 && weight <= 1.0)) {
    throw Error("fused ranker: weight " + std::to_string(weight) + " is not in [0, 1]");
  }
  return [order = std::move(order), appearance = std::move(appearance), weight,
          held_out = std::move(held_out)](std::size_t q) {
    QueryScores a = order(q);
    const QueryScores b = appearance(q);
    if (a.costs.size() != b.costs.size()) throw Error("fused ranker: ranker size mismatch");
    const int held = held_out.empty() ? -1 : held_out[q];
    // A median of 0 (every other cost 0, or none finite) leaves that term unscaled.
    const double ma = MedianCost(a.costs, held), mb = MedianCost(b.costs, held);
    const double sa = ma > 0.0 ? 1.0 / ma : 1.0, sb = mb > 0.0 ? 1.0 / mb : 1.0;
    for (std::size_t r = 0; r < a.costs.size(); ++r) {
      if (!std::isfinite(a.costs[r]) || !std::isfinite(b.costs[r])) {
        a.costs[r] = std::numeric_limits<double>::infinity();
        continue;
      }
      a.costs[r] = (1.0 - weight) * a.costs[r] * sa + weight * b.costs[r] * sb;
    }
    return a;
  };
}

Ranker FourierSignatureRanker(const std::vector<std::vector<float>>& references,
                              const std::vector<std::vector<float>>& queries) {
  return [&references, &queries](std::size_t q) {
    QueryScores s;
    for (const auto& r : references) {
      s.costs.push_back(FourierSignatureDistance(r, queries[q], kFourierCoefficients));
      s.headings.push_back(r.empty() || queries[q].empty()
                               ? 0.0
                               : FourierSignatureHeading(queries[q], r, kFourierCoefficients));
    }
    return s;
  };
}

namespace {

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

void SplitFirstPerLabel(const std::vector<Fingerprint>& all, std::vector<Fingerprint>* refs,
                        std::vector<Fingerprint>* queries) {
  std::map<std::string, bool> seen;
  for (const Fingerprint& f : all) {
    if (f.label.empty()) continue;
    if (!seen[f.label]) {
      seen[f.label] = true;
      refs->push_back(f);
    } else {
      queries->push_back(f);
    }
  }
}

RecognitionResult EvaluateRecognition(const std::string& name, const RecognitionSets& sets,
                                      const Ranker& ranker) {
  return EvaluateRecognition(name, sets.references, sets.queries, ranker, sets.held_out);
}

void SplitLeaveOneOut(const std::vector<Fingerprint>& all, std::vector<Fingerprint>* refs,
                      std::vector<Fingerprint>* queries, std::vector<int>* held_out) {
  std::map<std::string, int> count;
  for (const Fingerprint& f : all) {
    if (!f.label.empty()) ++count[f.label];
  }
  for (const Fingerprint& f : all) {
    if (f.label.empty()) continue;
    if (count[f.label] >= 2) {
      queries->push_back(f);
      held_out->push_back(static_cast<int>(refs->size()));
    }
    refs->push_back(f);
  }
}

std::string FormatRecognitionTable(const std::vector<RecognitionResult>& results) {
  std::string out;
  char line[256];
  // The name column: 30 wide, or as wide as the longest name (the columns stay aligned).
  int width = 30;
  for (const RecognitionResult& r : results) {
    width = std::max(width, static_cast<int>(std::min<std::size_t>(r.name.size(), 120)));
  }
  std::snprintf(line, sizeof(line), "%-*s %8s %10s %9s %9s %12s\n", width, "", "queries", "right %",
                "mean rank", "recall@3", "heading err");
  out += line;
  for (const RecognitionResult& r : results) {
    const double r3 =
        r.recall_at.empty() ? 0.0 : r.recall_at[std::min<std::size_t>(2, r.recall_at.size() - 1)];
    char heading[32] = "-";
    if (r.heading_samples > 0)
      std::snprintf(heading, sizeof(heading), "%.1f deg", r.heading_error_median_deg);
    std::snprintf(line, sizeof(line), "%-*s %8d %9.2f%% %9.2f %8.1f%% %12s\n", width,
                  r.name.c_str(), r.queries, 100.0 * r.success_rate, r.mean_rank, 100.0 * r3,
                  heading);
    out += line;
  }
  return out;
}

namespace {
void WriteResult(JsonWriter& w, const RecognitionResult& r) {
  w.Key(r.name).BeginObject();
  w.Key("success_rate").Number(r.success_rate);
  w.Key("mean_rank").Number(r.mean_rank);
  w.Key("right").Integer(r.right);
  w.Key("recall_at").BeginArray();
  for (double x : r.recall_at) w.Number(x);
  w.EndArray();
  w.Key("labels").BeginArray();
  for (const auto& l : r.labels) w.String(l);
  w.EndArray();
  w.Key("confusion").BeginArray();
  for (const auto& row : r.confusion) {
    w.BeginArray();
    for (int c : row) w.Integer(c);
    w.EndArray();
  }
  w.EndArray();
  w.Key("heading_samples").Integer(r.heading_samples);
  if (r.heading_samples > 0) {
    w.Key("heading_error_mean_deg").Number(r.heading_error_mean_deg);
    w.Key("heading_error_median_deg").Number(r.heading_error_median_deg);
  }
  if (r.fitted_temperature) w.Key("fitted_temperature").Number(*r.fitted_temperature);
  w.EndObject();
}
}  // namespace

std::string FormatRecognitionJson(const std::vector<RecognitionResult>& matchers,
                                  const std::vector<RecognitionResult>& baselines,
                                  const std::string& protocol,
                                  std::optional<double> heading_window_deg) {
  JsonWriter w;
  w.BeginObject();
  w.Key("protocol").String(protocol);
  if (heading_window_deg) {
    w.Key("heading_window_deg").Number(*heading_window_deg);
  } else {
    w.Key("heading_window_deg").Null();
  }
  const RecognitionResult* any =
      !matchers.empty() ? &matchers[0] : (!baselines.empty() ? &baselines[0] : nullptr);
  w.Key("queries").Integer(any ? any->queries : 0);
  w.Key("references").Integer(any ? any->references : 0);
  w.Key("matchers").BeginObject();
  for (const auto& r : matchers) WriteResult(w, r);
  w.EndObject();
  w.Key("baselines").BeginObject();
  for (const auto& r : baselines) WriteResult(w, r);
  w.EndObject();
  w.EndObject();
  return w.str();
}

RecognitionSets ReadRecognitionSets(const std::string& protocol, const std::string& labelled,
                                    const std::string& references, const std::string& queries) {
  RecognitionSets sets;
  if (!protocol.empty() && protocol != kFirstPerLabel && protocol != kLeaveOneOut) {
    throw Error("--protocol: unknown protocol '" + protocol +
                "' (first-per-label or leave-one-out)");
  }
  if (protocol == kLeaveOneOut) {
    if (labelled.empty()) throw Error("--protocol leave-one-out needs -i LABELLED.fp");
    if (!references.empty()) throw Error("--references is not used with --protocol leave-one-out");
    if (!queries.empty()) throw Error("--queries is not used with --protocol leave-one-out");
    sets.protocol = kLeaveOneOut;
    SplitLeaveOneOut(ReadFingerprintFile(labelled), &sets.references, &sets.queries,
                     &sets.held_out);
    if (sets.references.empty()) throw Error(labelled + ": no labelled fingerprints");
    if (sets.queries.empty())
      throw Error(labelled + ": no label has two fingerprints, nothing to leave out");
    return sets;
  }
  if (references == kFirstPerLabel || (references.empty() && !labelled.empty())) {
    if (labelled.empty()) throw Error("--references first-per-label needs -i FILE");
    SplitFirstPerLabel(ReadFingerprintFile(labelled), &sets.references, &sets.queries);
    if (sets.references.empty()) throw Error(labelled + ": no labelled fingerprints");
    if (!queries.empty()) {
      // The same split of another file (e.g. the same places in a changed world): its
      // non-first fingerprints are the queries.
      std::vector<Fingerprint> unused;
      sets.queries.clear();
      SplitFirstPerLabel(ReadFingerprintFile(queries), &unused, &sets.queries);
    }
  } else {
    if (references.empty()) throw Error("either -i LABELLED.fp or --references REFS.fp is needed");
    if (!labelled.empty()) throw Error("-i is only used with --references first-per-label");
    if (!protocol.empty())
      throw Error("--protocol splits -i's file; it is not used with a reference file");
    sets.protocol = kGivenSets;
    if (queries.empty()) throw Error("--queries is required with a reference file");
    sets.references = ReadFingerprintFile(references);
    sets.queries = ReadFingerprintFile(queries);
    if (sets.references.empty()) throw Error(references + ": no fingerprints in the file");
  }
  if (sets.queries.empty()) throw Error("no queries to evaluate");
  return sets;
}

std::optional<RecognitionResult> EvaluateFusedWithColour(
    const std::string& name, const RecognitionSets& sets, const Ranker& matcher,
    const std::string& reference_descriptors, const std::string& query_descriptors, double weight) {
  const auto ref_desc = ReadDescriptorFile(reference_descriptors);
  const auto query_desc =
      query_descriptors == reference_descriptors ? ref_desc : ReadDescriptorFile(query_descriptors);
  const auto r =
      DescriptorsOf(ref_desc, sets.references, reference_descriptors, DescriptorKind::kColour);
  const auto q =
      DescriptorsOf(query_desc, sets.queries, query_descriptors, DescriptorKind::kColour);
  if (std::none_of(r.begin(), r.end(), [](const auto& v) { return !v.empty(); })) {
    return std::nullopt;
  }
  return EvaluateRecognition(name, sets,
                             FusedRanker(matcher, DescriptorRanker(r, q), weight, sets.held_out));
}

std::vector<RecognitionResult> EvaluateBaselines(const RecognitionSets& sets,
                                                 const std::string& reference_descriptors,
                                                 const std::string& query_descriptors) {
  const auto ref_desc = ReadDescriptorFile(reference_descriptors);
  const auto query_desc =
      query_descriptors == reference_descriptors ? ref_desc : ReadDescriptorFile(query_descriptors);
  std::vector<RecognitionResult> rows;
  for (const DescriptorKind kind :
       {DescriptorKind::kColour, DescriptorKind::kRange, DescriptorKind::kFourier}) {
    const auto r = DescriptorsOf(ref_desc, sets.references, reference_descriptors, kind);
    const auto q = DescriptorsOf(query_desc, sets.queries, query_descriptors, kind);
    const bool any = std::any_of(r.begin(), r.end(), [](const auto& v) { return !v.empty(); });
    if (!any) continue;  // that sensor was not used (or an older file without that key)
    if (kind == DescriptorKind::kFourier) {
      rows.push_back(EvaluateRecognition("fourier_signature", sets, FourierSignatureRanker(r, q)));
    } else {
      rows.push_back(EvaluateRecognition(
          kind == DescriptorKind::kColour ? "colour_histogram" : "range_histogram", sets,
          DescriptorRanker(r, q)));
    }
  }
  // The bag of words, from the sidecar SIFT files (left out when there are none).
  const std::string ref_sift = SiftFileFor(reference_descriptors);
  const std::string query_sift = SiftFileFor(query_descriptors);
  if (mrpt::system::fileExists(ref_sift) && mrpt::system::fileExists(query_sift)) {
    const auto ref_by_id = ReadSiftFile(ref_sift);
    const auto query_by_id = query_sift == ref_sift ? ref_by_id : ReadSiftFile(query_sift);
    const auto of = [](const std::map<std::string, cv::Mat>& by_id,
                       const std::vector<Fingerprint>& fps) {
      std::vector<cv::Mat> out;
      for (const Fingerprint& f : fps) {
        const auto it = by_id.find(f.id);
        out.push_back(it == by_id.end() ? cv::Mat() : it->second);  // none: no camera
      }
      return out;
    };
    const auto r = of(ref_by_id, sets.references), q = of(query_by_id, sets.queries);
    if (std::any_of(r.begin(), r.end(), [](const cv::Mat& m) { return !m.empty(); })) {
      rows.push_back(
          EvaluateRecognition("bag_of_words", sets, BagOfWordsRanker(r, q, sets.held_out)));
    }
  }
  return rows;
}

}  // namespace fp
