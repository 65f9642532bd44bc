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
//    the angle between the matcher's heading and the true one (query phi − reference phi).
//  - fitted τ: the temperature of exp(−cost/τ) that maximises the mean log-probability of the
//    right reference normalised over all references (golden-section search on log τ), i.e.
//    the calibration of the cost → probability mapping on these data.
// Any ranker plugs in: the three matchers, or a peer baseline that scores references (colour
// and range histograms, Fourier signature, bag of words).
// Two protocols split one labelled file (fp-eval --protocol):
//  - first-per-label (the paper's): the first fingerprint of each label is its reference, the
//    others are queries;
//  - leave-one-out: every fingerprint whose label has at least two is a query against ALL the
//    others (its own entry held out); a label with one fingerprint is a distractor only
//    (reference, never query). Every same-place pair is then tried both ways, and the labels
//    of single places compete with the right one as in first-per-label.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fp/matching/matcher.h"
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
};

/// Runs the protocol for one ranker. `held_out`, when not empty, gives per query the index of
/// a reference that is not one for that query (leave-one-out: the query itself; -1: none); its
/// cost is ignored and its label only counts in R when another reference has it.
RecognitionResult EvaluateRecognition(const std::string& name,
                                      const std::vector<Fingerprint>& references,
                                      const std::vector<Fingerprint>& queries, const Ranker& ranker,
                                      const std::vector<int>& held_out = {});

/// The ranker of a matcher (all rotations; heading from the match). With `heading_window`
/// (radians): the robot's heading is known to within it — the query's relative to a reference
/// is query.pose.phi − reference.pose.phi — and only the rotations that agree with it compete
/// (MatchWithinHeading, heading_window.h; the paper's Table 1). Then every fingerprint needs a
/// pose: a missing one is an fp::Error naming it.
Ranker MatcherRanker(const Matcher& matcher, const std::vector<Fingerprint>& references,
                     const std::vector<Fingerprint>& queries,
                     std::optional<double> heading_window = std::nullopt);

/// A ranker that scores each query once and gives the same scores when asked again (copies
/// share them; one thread at a time): a matcher's row and the fused row below then align
/// each pair once.
Ranker Memoised(Ranker ranker);

/// A matcher's costs fused with an order-free appearance term (docs/design.md "Fused with
/// colour"): per query, each ranker's finite costs are divided by their median over the
/// references (the upper one of an even count; the query's own entry `held_out[q]` left out,
/// leave-one-out) and mixed as
/// (1 − weight) · order + weight · appearance; a cost that is +inf in either stays +inf; the
/// headings are `order`'s. The medians put the two on one scale without a fitted constant:
/// the string alignment's costs grow with the number of features, the χ² of histograms does
/// not. Throws fp::Error for a weight outside [0, 1].
Ranker FusedRanker(Ranker order, Ranker appearance, double weight, std::vector<int> held_out = {});

/// The ranker of a peer baseline: the χ² distance between descriptors (place_descriptor.h),
/// no heading. `references[r]` and `queries[q]` are the descriptors of the r-th reference and
/// the q-th query.
Ranker DescriptorRanker(const std::vector<std::vector<float>>& references,
                        const std::vector<std::vector<float>>& queries);

/// The ranker of the Fourier-signature baseline (fourier_signature.h): the L1 distance of the
/// magnitudes, the heading from the phases. Signatures as the .desc files store them
/// (kFourierCoefficients per band).
Ranker FourierSignatureRanker(const std::vector<std::vector<float>>& references,
                              const std::vector<std::vector<float>>& queries);

/// Splits labelled fingerprints: the first of each label becomes its reference, the rest
/// queries (file order). Unlabelled fingerprints are skipped.
void SplitFirstPerLabel(const std::vector<Fingerprint>& all, std::vector<Fingerprint>* references,
                        std::vector<Fingerprint>* queries);

/// Leave-one-out: every labelled fingerprint is a reference (file order); those whose label
/// has at least two fingerprints are also queries, and `held_out[q]` is the index of query q
/// among the references. Unlabelled fingerprints are skipped.
void SplitLeaveOneOut(const std::vector<Fingerprint>& all, std::vector<Fingerprint>* references,
                      std::vector<Fingerprint>* queries, std::vector<int>* held_out);

/// The protocol names of fp-eval --protocol.
inline constexpr const char* kFirstPerLabel = "first-per-label";
inline constexpr const char* kLeaveOneOut = "leave-one-out";
/// The protocol name of two separate files (--references REFS.fp --queries QUERIES.fp).
inline constexpr const char* kGivenSets = "given";

/// The paper-like text table (one row per result) and the JSON report (schema in README);
/// `protocol` (kFirstPerLabel, kLeaveOneOut or kGivenSets) is the report's "protocol" key, the
/// matchers' known-heading window (degrees; MatcherRanker) its "heading_window_deg" (null: the
/// heading unknown, all rotations).
std::string FormatRecognitionTable(const std::vector<RecognitionResult>& results);
std::string FormatRecognitionJson(const std::vector<RecognitionResult>& matchers,
                                  const std::vector<RecognitionResult>& baselines,
                                  const std::string& protocol = kFirstPerLabel,
                                  std::optional<double> heading_window_deg = std::nullopt);

/// The references and queries of one evaluation, as fp-eval is told them.
struct RecognitionSets {
  std::string protocol = kFirstPerLabel;
  std::vector<Fingerprint> references;
  std::vector<Fingerprint> queries;
  std::vector<int> held_out;  ///< leave-one-out: query q is references[held_out[q]]; else empty
};
/// `protocol` empty or kFirstPerLabel, with `labelled` a labelled .fp file: its first
/// fingerprint of each label is the reference, the rest queries (a `queries` file, when given,
/// supplies the queries instead: its fingerprints that are not the first of their label);
/// `references` = "first-per-label" says the same. kLeaveOneOut with `labelled`: the
/// leave-one-out split of it (SplitLeaveOneOut; no `queries`). With `references` and `queries`
/// two .fp files (`labelled` and `protocol` empty) the protocol is kGivenSets. Throws fp::Error
/// naming the file or option on a wrong combination or protocol name, an empty reference set
/// or no queries.
RecognitionSets ReadRecognitionSets(const std::string& protocol, const std::string& labelled,
                                    const std::string& references, const std::string& queries);

/// EvaluateRecognition on the sets (their held-out references excluded per query).
RecognitionResult EvaluateRecognition(const std::string& name, const RecognitionSets& sets,
                                      const Ranker& ranker);

/// fp-eval's weight of colour in the fused row (--colour-weight): chosen on Table 1, offices
/// protocol, seed 2, among 0.1–0.7, and measured on seeds 1 and 3 and on the photos
/// (docs/design.md "Fused with colour").
inline constexpr double kDefaultColourWeight = 0.3;

/// The row `name` of `matcher` fused (FusedRanker, `weight`) with the colour histogram of the
/// descriptor files (as EvaluateBaselines reads them); nullopt when no reference has a colour
/// descriptor (no camera).
std::optional<RecognitionResult> EvaluateFusedWithColour(
    const std::string& name, const RecognitionSets& sets, const Ranker& matcher,
    const std::string& reference_descriptors, const std::string& query_descriptors, double weight);

/// The peer baselines' rows (colour and range histograms, Fourier signature) for the sets, from the
/// descriptor files of the references and of the queries (fp-extract --descriptors); a baseline
/// whose sensor was not used (no reference has that descriptor) is left out.
std::vector<RecognitionResult> EvaluateBaselines(const RecognitionSets& sets,
                                                 const std::string& reference_descriptors,
                                                 const std::string& query_descriptors);

}  // namespace fp
