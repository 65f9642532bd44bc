// Fitting what the matcher uses so that it recognises places, not so that u predicts
// re-observations (calibration.h): the uncertainty bounds per feature type, the occlusion and
// modality costs of the global alignment, and the temperature τ of the likelihood exp(−cost/τ)
// (matcher.h), from experience — a time-ordered drive whose fingerprints carry the place they
// were taken at (a truth room, or a cluster of poses; PlacesByPose).
//
// The protocol is the paper's (§6, Table 1): the first fingerprint of each place is its
// reference, every later one of a place is a query. The objective is discriminative: the mean
// log-probability that a query is matched to its own place rather than to the others,
//   log P(own) = −c_own/τ − log Σ_places exp(−c_place/τ),
// with c the cost of global alignment with uncertainty against the place's reference. The
// costs are piecewise linear in the parameters (the minimum over alignments), so the gradient
// is taken by finite differences with a step wide enough to span the kinks; Ceres' gradient
// solver (L-BFGS) minimises. The last queries in time are kept out of the fit: after every
// iteration the held-out objective is evaluated and the parameters of its best iteration are
// kept (early stopping), so that the fit cannot win by learning the fitted queries alone;
// fp-calibrate then gives the matcher that fit only if it recognises more held-out queries than
// the start (MostRecognising).
//
// Parametrised inside their ranges by construction: each type's low/high inside the range of
// the values the experience holds (lo < low < high < hi, as calibration.h), its min u =
// max u · σ(a) (so 0 < min < max <= 1), and the costs and τ as exponentials (> 0). Only the
// ratio of the costs to τ matters to the probabilities, and the cross-modality cost (1 by
// default) is kept as the unit.
//
// With a heading window (the robot will match knowing its heading, fp-eval --heading-window,
// heading_window.h) the fit matches the same way: a pair of posed fingerprints only takes the
// rotations that agree with their poses' difference (MatchWithinHeading), so the costs it
// fits are those the matcher will compare. A query whose own place has no such rotation cannot
// be recognised by any parameters: it counts as wrong in top-1 and is left out of the mean
// log-probability (which would be −∞ whatever the fit did).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fp/matching/cost_model.h"
#include "fp/model/fingerprint.h"
#include "fp/model/uncertainty.h"

namespace fp {

/// What the matcher and the likelihood use: the fit's parameters.
struct MatchingParameters {
  UncertaintyModel uncertainty;
  CostOptions costs;
};

struct DiscriminativeOptions {
  int max_iterations = 20;
  /// At most this many fitted queries (evenly spread over the drive), for time.
  int max_queries = 200;
  /// Finite-difference step in the solver's (unconstrained) parameters.
  double step = 0.05;
  /// Fewer values of a type than this → its bounds are not fitted.
  int min_values = 20;
  /// The heading is known to within this many radians (from the poses): match within it, in
  /// the fit as in the test. Unset: all rotations.
  std::optional<double> heading_window;
};

/// The objective's figures for one set of parameters on one set of queries.
struct RecognitionScore {
  int queries = 0;
  double mean_log_probability = 0.0;  ///< of the own place
  double top1 = 0.0;                  ///< share of queries whose own place costs least
};

struct DiscriminativeResult {
  bool fitted = false;
  std::string message;  ///< why not, or what was fitted and when it stopped
  MatchingParameters before, after;
  int places = 0;
  RecognitionScore fit_before, fit_after, held_out_before, held_out_after;
  int iterations = 0;      ///< solver iterations run
  int best_iteration = 0;  ///< the iteration kept (0: the start, i.e. nothing better held out)
  /// The INI keys ("section", "key") the fit changed, for writing them back.
  std::vector<std::pair<std::string, std::string>> fitted_keys;
};

/// The Table 1 score of `parameters` on the queries of `sequence` (places `place_of`) from
/// position `from` to `to` (references: the first fingerprint of each place anywhere), over all
/// rotations or within `heading_window` radians of the poses' difference.
RecognitionScore ScoreRecognition(const std::vector<Fingerprint>& sequence,
                                  const std::vector<std::string>& place_of, std::size_t from,
                                  std::size_t to, const UncertaintyModel& extracted_with,
                                  const MatchingParameters& parameters,
                                  std::optional<double> heading_window = std::nullopt);

/// Parameters the matcher could be given (fp-calibrate's base, its recognition fit) and how
/// they score on the held-out queries.
struct RecognitionCandidate {
  std::string name;
  MatchingParameters parameters;
  RecognitionScore held_out;
};

/// The index of the candidate the held-out queries support: the first of those that recognise
/// most of them (top-1, the user's outcome). A later candidate must recognise more than an
/// earlier one to be kept — a likelier own place (the fit's objective, only a smooth stand-in for
/// top-1) is not enough: a fit that raises the held-out log-probability but recognises no more
/// held-out queries can lose much of Table 1 (docs/results.md "Calibration";
/// docs/design.md "Keeping a fit only when it recognises more"). Precondition: not empty.
std::size_t MostRecognising(const std::vector<RecognitionCandidate>& candidates);

/// Fits from the queries before position `held_out_from` and stops early on those after it.
/// `extracted_with` is the uncertainty model the fingerprints' u were computed with; the fit
/// starts from `base`. Fewer than two places, no query, or no iteration better than the start
/// on the held-out queries: not fitted, `base` kept (and said why).
DiscriminativeResult FitDiscriminatively(const std::vector<Fingerprint>& sequence,
                                         const std::vector<std::string>& place_of,
                                         std::size_t held_out_from,
                                         const UncertaintyModel& extracted_with,
                                         const MatchingParameters& base,
                                         const DiscriminativeOptions& options);

}  // namespace fp
