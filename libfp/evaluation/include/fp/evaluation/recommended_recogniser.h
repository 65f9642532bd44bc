// The recommended recogniser: what fp-eval heads its table with and fp-match ranks by unless told
// otherwise. It is the matcher with uncertainty (paper §4.1) fused with an order-free appearance
// term, the colour histogram (FusedRanker, rankers.h; docs/design.md "Fused with colour"), at
// [matching] colour_weight — which fp-calibrate --images fits on labelled photos
// (calibration/colour_weight_fit.h) — and the matcher alone when that weight is 0 or no colour
// histogram is at hand (no camera, or no descriptors given). The string alignment sees the order
// of a place's features and nothing of the colours between them, the histogram the colours and no
// order; how much each counts depends on the places, so the weight is learnt from them.
#pragma once

#include <string>
#include <vector>

#include "fp/matching/cost_model.h"
#include "fp/matching/match_report.h"
#include "fp/model/fingerprint.h"

namespace fp {

/// The name of the fused recogniser's row (fp-eval) and ranking (fp-match).
inline constexpr const char* kFusedWithColour = "global_alignment_uncertainty_colour";

/// The recommended recogniser's name: kFusedWithColour when `colour_weight` > 0 and the colour
/// histograms are at hand (`have_colour`), else the matcher with uncertainty's.
std::string RecommendedRecogniser(double colour_weight, bool have_colour);

/// fp-match's ranking by the fused recogniser at `options.colour_weight`: for each query every
/// reference by its fused cost (FusedRanker: the matcher with uncertainty's cost and the colour
/// histogram's χ², each divided by its median over the references), best first (ties: the lower
/// index). A reference's match (heading, rotation, path) is the matcher's, its cost the fused
/// one, in units of the query's median costs; the likelihood is exp(−cost/τ) with τ =
/// `options.probability_temperature`, the probability that normalised over the references.
/// `reference_colour[r]` and `query_colour[q]` are the colour histograms (place_descriptor.h; an
/// empty one scores +inf, last).
std::vector<QueryRanking> RankFusedWithColour(
    const std::vector<Fingerprint>& references, const std::vector<Fingerprint>& queries,
    const std::vector<std::vector<float>>& reference_colour,
    const std::vector<std::vector<float>>& query_colour, const CostOptions& options);

}  // namespace fp
