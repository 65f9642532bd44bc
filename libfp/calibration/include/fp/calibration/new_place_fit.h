// Fitting the likelihood of "a place not in the map" (topo-slam's new-place likelihood,
// pomdp.h NewPlaceLikelihood::kMapAverage) from experience: how a fingerprint taken at a place
// the robot has not been to compares with one taken at a place it has.
//
// topo-slam weighs the hypothesis "this is a new place" by
//   L_new = (m · exp(−d · n / τ) + Σ_p exp(−c_p / τ)) / (m + P),
// the average likelihood of the P places mapped so far, with m = new_place_prior_count places
// at the fixed likelihood of a match of d = new_node_dissimilarity per feature (n the event's
// features, c_p its cost against place p, τ the temperature, as topo-slam tempers it for an
// event of n features: pomdp.h, fingerprint_evidence_features). The map average alone cannot tell
// a new place from a known one — it is what a new place looks like on average — so d is what
// the fit moves: the cost per feature above which a match says "not here".
//
// The experience is replayed in time order as topo-slam would map it: the map at an event is
// the first fingerprint (the reference) of every place passed before it. An event at a place
// not yet passed is a *new place*; an event at a place passed at least `min_events_apart`
// events earlier is a *revisit* (nearer ones are the same pass). With the prior π that an event
// is new — the share of new places among the fitted events — and a known place's 1 − π spread
// evenly over the P places,
//   P(new | new place) = π L_new / (π L_new + (1 − π) mean_p exp(−c_p/τ)),
//   P(own | revisit)   = ((1 − π)/P) exp(−c_own/τ) / (the same),
// and the objective is the mean log-probability of the right class over the events. Smooth in
// log d, but flat where the fixed likelihood is negligible: the best of a grid over the events'
// costs per feature starts Ceres' gradient solver (L-BFGS, analytic gradient). The last events
// in time are kept out of the fit; the fit is kept only if it also raises their objective.
//
// Two other objectives are not used (apps/fp-calibrate/README.md; docs/results.md "Calibration"):
// the two classes' means averaged with equal weight, which a drive with many revisits per new place
// pushes towards d = 0 (every event a new place); and a choice between "new" and only the place the
// drive points to, at the odds new_place_weight, whose d makes topo-slam map more nodes and
// recognise fewer revisits than the base.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fp/calibration/discriminative_fit.h"
#include "fp/model/fingerprint.h"
#include "fp/model/uncertainty.h"

namespace fp {

struct NewPlaceOptions {
  /// m: the prior count of places at the fixed likelihood ([localization] new_place_prior_count).
  double prior_count = 5.0;
  /// The features' worth of evidence a fingerprint counts as at most: an event of n features
  /// takes τ·max(1, n / this) ([localization] fingerprint_evidence_features; 0: τ).
  double evidence_features = 12.0;
  /// An event at a known place counts as a revisit when that place's reference is at least this
  /// many events earlier.
  int min_events_apart = 10;
  /// At most this many events scored per part (evenly spread over it), for time.
  int max_events = 300;
  int max_iterations = 50;
};

/// The objective's figures for one d on one part of the drive.
struct NewPlaceScore {
  int new_places = 0;
  int revisits = 0;
  double mean_log_probability = 0.0;  ///< of the right class, over the events
  /// The shares of new places with P(new) > 1/2 and of revisits with P(new) < 1/2.
  double new_right = 0.0;
  double revisit_right = 0.0;
};

struct NewPlaceFit {
  bool fitted = false;
  std::string message;  ///< why not, or what was fitted
  double before = 0.0;  ///< new_node_dissimilarity at the start
  double after = 0.0;   ///< fitted (== before when not fitted)
  NewPlaceScore fit_before, fit_after, held_out_before, held_out_after;
};

/// Fits d from the events before `held_out_from` (places `place_of`, "" = no place), under the
/// matcher `parameters` (their u recomputed from `extracted_with`, as discriminative_fit.h).
/// Fewer than two new places or two revisits in the fitted part, or a fit that does not raise
/// the held-out objective: not fitted, `dissimilarity` kept (and said why).
NewPlaceFit FitNewPlaceLikelihood(const std::vector<Fingerprint>& sequence,
                                  const std::vector<std::string>& place_of,
                                  std::size_t held_out_from, const UncertaintyModel& extracted_with,
                                  const MatchingParameters& parameters, double dissimilarity,
                                  const NewPlaceOptions& options);

}  // namespace fp
