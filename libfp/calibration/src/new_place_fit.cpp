#include "fp/calibration/new_place_fit.h"

#include <ceres/first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <limits>
#include <map>

#include "fp/calibration/experience.h"
#include "fp/matching/global_alignment.h"
#include "fp/matching/matcher.h"
#include "quiet_solver.h"
#include "solver_outcome.h"

namespace fp {
namespace {

double Sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

// log(exp(a) + exp(b)) without overflow.
double LogAddExp(double a, double b) {
  const double top = std::max(a, b);
  return top + std::log1p(std::exp(std::min(a, b) - top));
}

// What the objective needs of one scored event: its log-likelihoods l_p = −c_p/τ against the
// places mapped before it, summarised.
struct Event {
  double features = 0.0;    // n
  double tau = 1.0;         // the temperature of its likelihoods (τ, tempered as topo-slam does)
  int own = -1;             // its place's index among the references; -1: a new place
  double log_sum = 0.0;     // S = log Σ_p exp(l_p)
  double log_places = 0.0;  // log P
  double best = 0.0;        // max_p l_p
  double own_log = 0.0;     // l_own (revisits)
};

// The events of [from, to) that are new places or revisits (the first event of the drive, with
// no place mapped before it, is neither), at most `max_events` evenly spread.
std::vector<std::size_t> EventsToScore(const std::vector<std::string>& place_of, std::size_t from,
                                       std::size_t to, int min_apart, int max_events) {
  std::map<std::string, std::size_t> first;
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < std::min(to, place_of.size()); ++i) {
    if (place_of[i].empty()) continue;
    const auto [it, is_new] = first.emplace(place_of[i], i);
    const bool counts = is_new ? first.size() > 1
                               : i - it->second >= static_cast<std::size_t>(std::max(min_apart, 1));
    if (counts && i >= from) chosen.push_back(i);
  }
  if (max_events <= 0 || static_cast<int>(chosen.size()) <= max_events) return chosen;
  std::vector<std::size_t> thinned;
  for (int k = 0; k < max_events; ++k) {
    thinned.push_back(
        chosen[static_cast<std::size_t>(k) * chosen.size() / static_cast<std::size_t>(max_events)]);
  }
  return thinned;
}

// Each chosen event aligned with the reference of every place mapped before it (two threads:
// the alignments are the whole cost of the fit).
std::vector<Event> Align(const std::vector<Fingerprint>& sequence,
                         const std::vector<std::string>& place_of,
                         const std::vector<std::size_t>& chosen,
                         const UncertaintyModel& extracted_with, const MatchingParameters& m,
                         double evidence_features) {
  // The references in time order, and each place's index among them.
  std::vector<std::size_t> references;
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < place_of.size(); ++i) {
    if (place_of[i].empty() || index.count(place_of[i])) continue;
    index[place_of[i]] = static_cast<int>(references.size());
    references.push_back(i);
  }
  std::vector<Fingerprint> reweighted(references.size());
  for (std::size_t r = 0; r < references.size(); ++r) {
    reweighted[r] = RecomputedUncertainty(sequence[references[r]], extracted_with, m.uncertainty);
  }
  const GlobalAlignment ga(CostModel(m.costs), true);
  const double tau = m.costs.probability_temperature;
  std::vector<Event> events(chosen.size());
  const auto run = [&](std::size_t first, std::size_t stride) {
    for (std::size_t k = first; k < chosen.size(); k += stride) {
      const std::size_t i = chosen[k];
      const Fingerprint query = RecomputedUncertainty(sequence[i], extracted_with, m.uncertainty);
      const int own = index.at(place_of[i]);
      Event& e = events[k];
      e.features = static_cast<double>(query.size());
      // topo-slam's event temperature (pomdp.h, fingerprint_evidence_features).
      e.tau = EvidenceTemperature(tau, query.size(), evidence_features);
      e.own = references[static_cast<std::size_t>(own)] == i ? -1 : own;
      std::vector<double> ll;
      for (std::size_t r = 0; r < references.size() && references[r] < i; ++r) {
        ll.push_back(-ga.Cost(reweighted[r], query) / e.tau);
      }
      const double best = *std::max_element(ll.begin(), ll.end());
      double sum = 0.0;
      for (double l : ll) sum += std::exp(l - best);
      e.log_sum = best + std::log(sum);
      e.log_places = std::log(static_cast<double>(ll.size()));
      e.best = best;
      if (e.own >= 0) e.own_log = ll[static_cast<std::size_t>(e.own)];
    }
  };
  // std::async, not std::thread: an exception of either half reaches the caller (a joinable
  // std::thread unwound by one would end the process), and the future waits for its half.
  auto other = std::async(std::launch::async, run, 1, 2);
  run(0, 2);
  other.get();
  return events;
}

// What the likelihood and the posterior take besides d and the event: m and the prior π of a
// new place.
struct Model {
  double prior_count;                     // m
  double log_prior_new, log_prior_known;  // log π, log(1 − π)
};

// The objective's parts at θ = log d: each event's log-probability of its class and its
// derivative in θ.
struct EventTerm {
  double log_probability;
  double derivative;
  double new_share;  // P(new)
};

EventTerm Term(const Event& e, double theta, const Model& m) {
  const double f = -std::exp(theta) * e.features / e.tau;  // log of the fixed likelihood
  const double a = std::log(m.prior_count) + f;
  const double places = std::exp(e.log_places);
  const double log_new = LogAddExp(a, e.log_sum) - std::log(m.prior_count + places);
  const double g = Sigmoid(a - e.log_sum) * f;  // d log L_new / dθ
  // The posterior's normaliser: log(π L_new + (1 − π) mean_p exp(l_p)).
  const double new_part = m.log_prior_new + log_new;
  const double known_part = m.log_prior_known + e.log_sum - e.log_places;
  const double normaliser = LogAddExp(new_part, known_part);
  const double new_share = Sigmoid(new_part - known_part);  // P(new); d/dθ: new_share · g
  if (e.own < 0) return {new_part - normaliser, g * (1.0 - new_share), new_share};
  return {m.log_prior_known - e.log_places + e.own_log - normaliser, -new_share * g, new_share};
}

NewPlaceScore ScoreEvents(const std::vector<Event>& events, double theta, const Model& m,
                          double* gradient = nullptr) {
  NewPlaceScore s;
  double sum = 0.0, derivative = 0.0;
  for (const Event& e : events) {
    const EventTerm t = Term(e, theta, m);
    sum += t.log_probability, derivative += t.derivative;
    if (e.own < 0) {
      ++s.new_places;
      s.new_right += t.new_share > 0.5 ? 1.0 : 0.0;
    } else {
      ++s.revisits;
      s.revisit_right += t.new_share < 0.5 ? 1.0 : 0.0;
    }
  }
  const double n = std::max<double>(static_cast<double>(events.size()), 1.0);
  s.mean_log_probability = sum / n;
  s.new_right /= std::max(s.new_places, 1);
  s.revisit_right /= std::max(s.revisits, 1);
  if (gradient) *gradient = derivative / n;
  return s;
}

// −(the mean log-probability) of the fitted events, in θ = log d.
class Objective : public ceres::FirstOrderFunction {
 public:
  Objective(const std::vector<Event>& events, const Model& model)
      : events_(events), model_(model) {}
  int NumParameters() const override { return 1; }
  bool Evaluate(const double* p, double* cost, double* gradient) const override {
    double g = 0.0;
    *cost = -ScoreEvents(events_, p[0], model_, &g).mean_log_probability;
    if (gradient) gradient[0] = -g;
    // Far out (θ ≳ 700) the likelihood's derivative is 0 · ∞ = NaN; reported as valid, a NaN
    // gradient aborts Ceres' line search, reported as invalid the search steps back.
    return std::isfinite(*cost) && (!gradient || std::isfinite(gradient[0]));
  }

 private:
  const std::vector<Event>& events_;
  Model model_;
};

}  // namespace

NewPlaceFit FitNewPlaceLikelihood(const std::vector<Fingerprint>& sequence,
                                  const std::vector<std::string>& place_of,
                                  std::size_t held_out_from, const UncertaintyModel& extracted_with,
                                  const MatchingParameters& parameters, double dissimilarity,
                                  const NewPlaceOptions& options) {
  NewPlaceFit r;
  r.before = r.after = dissimilarity;
  const auto events_of = [&](std::size_t from, std::size_t to) {
    return Align(sequence, place_of,
                 EventsToScore(place_of, from, to, options.min_events_apart, options.max_events),
                 extracted_with, parameters, options.evidence_features);
  };
  const std::vector<Event> fit = events_of(0, held_out_from);
  const std::vector<Event> held = events_of(held_out_from, sequence.size());
  int new_places = 0;
  for (const Event& e : fit) new_places += e.own < 0 ? 1 : 0;
  const auto revisits = static_cast<int>(fit.size()) - new_places;
  // π: the share of new places among the fitted events (for the held-out ones too). m = 0 would
  // leave d nothing to weigh.
  const double prior_new = (new_places + 0.5) / (static_cast<double>(fit.size()) + 1.0);
  const Model m{std::max(options.prior_count, 1e-9), std::log(prior_new), std::log1p(-prior_new)};
  double theta = std::log(dissimilarity);
  r.fit_before = r.fit_after = ScoreEvents(fit, theta, m);
  r.held_out_before = r.held_out_after = ScoreEvents(held, theta, m);
  if (new_places < 2 || revisits < 2) {
    r.message = "fewer than two new places or two revisits fitted: new_node_dissimilarity kept";
    return r;
  }
  // The objective is flat where the fixed likelihood is negligible beside the map's (d far
  // above every cost per feature, as the default is under a fit that rescaled the costs): the
  // solver starts from the best of a log-spaced grid over the range of the events' best costs
  // per feature.
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const Event& e : fit) {
    const double per_feature = -e.best * e.tau / std::max(e.features, 1.0);
    if (per_feature > 0.0) lo = std::min(lo, per_feature), hi = std::max(hi, per_feature);
  }
  if (hi > 0.0) {
    const int steps = 48;
    double best = ScoreEvents(fit, theta, m).mean_log_probability;
    for (int k = 0; k <= steps; ++k) {
      const double t = std::log(0.5 * lo) + std::log(4.0 * hi / lo) * k / steps;
      const double v = ScoreEvents(fit, t, m).mean_log_probability;
      if (v > best) best = v, theta = t;
    }
  }
  ceres::GradientProblem problem(new Objective(fit, m));
  ceres::GradientProblemSolver::Options so;
  so.logging_type = ceres::SILENT;
  QuietSolverLog();
  so.max_num_iterations = options.max_iterations;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(so, problem, &theta, &summary);
  const NewPlaceScore fit_after = ScoreEvents(fit, theta, m);
  const NewPlaceScore held_after = ScoreEvents(held, theta, m);
  const std::string counts = std::to_string(fit.size()) + " fitted and " +
                             std::to_string(held.size()) + " held-out events";
  if (!std::isfinite(theta) ||
      fit_after.mean_log_probability <= r.fit_before.mean_log_probability) {
    r.message = "no d does better than the base on the fitted events (" + counts +
                "): new_node_dissimilarity kept";
    return r;
  }
  if (!held.empty() && held_after.mean_log_probability <= r.held_out_before.mean_log_probability) {
    char fitted[64];
    std::snprintf(fitted, sizeof(fitted), "%.4g", std::exp(theta));
    r.message = std::string("the fit (d = ") + fitted + ") did not raise the held-out objective (" +
                counts + "): new_node_dissimilarity kept";
    return r;
  }
  r.after = std::exp(theta);
  r.fit_after = fit_after;
  r.held_out_after = held_after;
  r.fitted = true;
  r.message = "new_node_dissimilarity from " + counts + " (" + SolverOutcome(summary) + ")";
  return r;
}

}  // namespace fp
