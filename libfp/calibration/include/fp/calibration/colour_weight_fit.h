// Fitting the colour weight of the recommended recogniser (evaluation/recommended_recogniser.h:
// the matcher with uncertainty fused with the colour histogram at [matching] colour_weight) on
// labelled photos, as fp-calibrate --images does — the paper's spirit of learning the model from
// experience, for the one number that says how much the colours between the features count
// beside their order. ("Photos" below: any labelled places with a colour histogram, a robot
// camera's too.)
//
// Held out as the protocols hold out (no photo is ever its own reference): each photo of a place
// with several photos is in turn the query, each other photo of its place in turn that place's
// reference, and every other place is represented by one of its photos. The objective is the
// expected share of queries recognised — the paper's first-per-label protocol (one reference per
// place) averaged over which photo each place's reference is, instead of hanging on which photo
// came first:
//   E(q) = mean over p in q's place, p ≠ q, of  Π over the other places P of
//          |{r ∈ P : c_q(r) > c_q(p)}| / |P|,
// c_q(r) the fused cost of photo r for query q (each term divided by its median over the other
// photos, as FusedRanker, rankers.h). Not leave-one-out's top-1 against all the other photos:
// where a room's photos were taken a step apart, the nearest one wins that, which rewards what
// matches near-duplicates, while a map holds one reference per place
// (docs/design.md "Fused with colour").
//
// The candidates are the weights 0, step, 2·step, ..., 1; the kept one is the middle of the widest
// run of neighbouring candidates that reach the best objective (its lower middle; the lowest such
// run when several are as wide): a weight inside a plateau keeps its figure when the photos change
// a little, one at its edge may not. Comparisons are strict (a tie recognises nothing).
//
// Also given, to judge the fit: each candidate's leave-one-out share (a query's place ranked first
// against all the other photos), and a cross-validated estimate — each query's weight fitted on
// the other photos alone, then that photo scored with it: what the fit gives a photo it has not
// seen.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fp {

struct ColourWeightFitOptions {
  double step = 0.05;  ///< spacing of the candidate weights, in (0, 1]
};

/// One candidate weight and its figures on the photos (shares in [0, 1]).
struct ColourWeightCandidate {
  double weight = 0.0;
  double first_per_label = 0.0;  ///< the objective: E(q) averaged over the queries
  double leave_one_out = 0.0;    ///< share of queries whose place is ranked first
};

struct ColourWeightFit {
  std::size_t photos = 0;                         ///< labelled photos
  std::size_t places = 0;                         ///< their labels
  std::size_t queries = 0;                        ///< photos whose place has another photo
  std::vector<ColourWeightCandidate> candidates;  ///< in increasing weight
  std::size_t kept = 0;                           ///< index of the chosen candidate
  /// Cross-validated: each query scored with the weight fitted without it (shares over the
  /// queries for which a place with two photos remains; `cross_validated_queries` of them).
  std::size_t cross_validated_queries = 0;
  double cross_validated_first_per_label = 0.0;
  double cross_validated_leave_one_out = 0.0;
  double cross_validated_weight_min = 0.0, cross_validated_weight_max = 0.0;

  double weight() const { return candidates[kept].weight; }
};

/// Fits the weight. `order[q][r]` and `colour[q][r]` are the matcher with uncertainty's cost and
/// the colour histogram's χ² of photo r as the reference of query photo q (N × N; the diagonal is
/// never used; +inf: no score, never a photo's best); `labels[i]` is photo i's place (empty:
/// not used). Throws fp::Error when the sizes differ, the step is outside (0, 1], or no place has
/// two photos.
ColourWeightFit FitColourWeight(const std::vector<std::vector<double>>& order,
                                const std::vector<std::vector<double>>& colour,
                                const std::vector<std::string>& labels,
                                const ColourWeightFitOptions& options = {});

}  // namespace fp
