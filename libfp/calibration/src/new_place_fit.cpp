#include "fp/calibration/new_place_fit.h"

#include <ceres/first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

#include "fp/matching/global_alignment.h"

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
  int own = -1;             // its place's index among the references; -1: a new place
  double log_sum = 0.0;     // S = log Σ_p exp(l_p)
  double best = 0.0;        // max_p l_p
  double own_log = 0.0;     // l_own (revisits)
  double log_places = 0.0;  // log P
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
                         const UncertaintyModel& extracted_with, const MatchingParameters& m) {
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
      e.own = references[static_cast<std::size_t>(own)] == i ? -1 : own;
      std::vector<double> ll;
      for (std::size_t r = 0; r < references.size() && references[r] < i; ++r) {
        ll.push_back(-ga.Cost(reweighted[r], query) / tau);
      }
      e.best = *std::max_element(ll.begin(), ll.end());
      double sum = 0.0;
      for (double l : ll) sum += std::exp(l - e.best);
      e.log_sum = e.best + std::log(sum);
      if (e.own >= 0) e.own_log = ll[static_cast<std::size_t>(e.own)];
      e.log_places = std::log(static_cast<double>(ll.size()));
    }
  };
  std::thread other(run, 1, 2);
  run(0, 2);
  other.join();
  return events;
}

// The objective's parts at θ = log d: each event's log-probability of its class and its
// derivative in θ.
struct EventTerm {
  double log_probability;
  double derivative;
  double log_new;  // log L_new
};

EventTerm Term(const Event& e, double theta, double tau, double prior_count) {
  const double f = -std::exp(theta) * e.features / tau;  // log of the fixed likelihood
  const double a = std::log(prior_count) + f;
  const double places = std::exp(e.log_places);
  const double log_new = LogAddExp(a, e.log_sum) - std::log(prior_count + places);
  const double g = Sigmoid(a - e.log_sum) * f;  // d log L_new / dθ
  if (e.own < 0) {
    const double x = log_new - (e.log_sum - e.log_places);
    return {log_new - LogAddExp(log_new, e.log_sum - e.log_places), g * (1.0 - Sigmoid(x)),
            log_new};
  }
  const double x = e.log_places + log_new - e.log_sum;
  return {e.own_log - LogAddExp(e.log_places + log_new, e.log_sum), -Sigmoid(x) * g, log_new};
}

NewPlaceScore ScoreEvents(const std::vector<Event>& events, double theta, double tau,
                          double prior_count, double* gradient = nullptr) {
  NewPlaceScore s;
  double sum_new = 0.0, sum_revisit = 0.0, d_new = 0.0, d_revisit = 0.0;
  for (const Event& e : events) {
    const EventTerm t = Term(e, theta, tau, prior_count);
    if (e.own < 0) {
      ++s.new_places, sum_new += t.log_probability, d_new += t.derivative;
      s.new_right += t.log_new > e.best ? 1.0 : 0.0;
    } else {
      ++s.revisits, sum_revisit += t.log_probability, d_revisit += t.derivative;
      s.revisit_right += e.own_log > t.log_new ? 1.0 : 0.0;
    }
  }
  const double nn = std::max(s.new_places, 1), nr = std::max(s.revisits, 1);
  s.mean_log_probability = 0.5 * (sum_new / nn + sum_revisit / nr);
  s.new_right /= nn;
  s.revisit_right /= nr;
  if (gradient) *gradient = 0.5 * (d_new / nn + d_revisit / nr);
  return s;
}

// −(the balanced mean log-probability) of the fitted events, in θ = log d.
class Objective : public ceres::FirstOrderFunction {
 public:
  Objective(const std::vector<Event>& events, double tau, double prior_count)
      : events_(events), tau_(tau), prior_count_(prior_count) {}
  int NumParameters() const override { return 1; }
  bool Evaluate(const double* p, double* cost, double* gradient) const override {
    double g = 0.0;
    *cost = -ScoreEvents(events_, p[0], tau_, prior_count_, &g).mean_log_probability;
    if (gradient) gradient[0] = -g;
    return std::isfinite(*cost);
  }

 private:
  const std::vector<Event>& events_;
  double tau_, prior_count_;
};

}  // namespace

NewPlaceFit FitNewPlaceLikelihood(const std::vector<Fingerprint>& sequence,
                                  const std::vector<std::string>& place_of,
                                  std::size_t held_out_from, const UncertaintyModel& extracted_with,
                                  const MatchingParameters& parameters, double dissimilarity,
                                  const NewPlaceOptions& options) {
  NewPlaceFit r;
  r.before = r.after = dissimilarity;
  const double tau = parameters.costs.probability_temperature;
  const double m = std::max(options.prior_count, 1e-9);  // 0 would leave d nothing to weigh
  const auto events_of = [&](std::size_t from, std::size_t to) {
    return Align(sequence, place_of,
                 EventsToScore(place_of, from, to, options.min_events_apart, options.max_events),
                 extracted_with, parameters);
  };
  const std::vector<Event> fit = events_of(0, held_out_from);
  const std::vector<Event> held = events_of(held_out_from, sequence.size());
  double theta = std::log(dissimilarity);
  r.fit_before = r.fit_after = ScoreEvents(fit, theta, tau, m);
  r.held_out_before = r.held_out_after = ScoreEvents(held, theta, tau, m);
  if (r.fit_before.new_places < 2 || r.fit_before.revisits < 2) {
    r.message = "fewer than two new places or two revisits fitted: new_node_dissimilarity kept";
    return r;
  }
  // The objective is flat where the fixed likelihood is negligible beside the map's (d far
  // above every cost per feature, as the default is under a fit that rescaled the costs): the
  // solver starts from the best of a log-spaced grid over the range of the events' best costs
  // per feature.
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const Event& e : fit) {
    const double per_feature = -e.best * tau / std::max(e.features, 1.0);
    if (per_feature > 0.0) lo = std::min(lo, per_feature), hi = std::max(hi, per_feature);
  }
  if (hi > 0.0) {
    const int steps = 48;
    double best = ScoreEvents(fit, theta, tau, m).mean_log_probability;
    for (int k = 0; k <= steps; ++k) {
      const double t = std::log(0.5 * lo) + std::log(4.0 * hi / lo) * k / steps;
      const double v = ScoreEvents(fit, t, tau, m).mean_log_probability;
      if (v > best) best = v, theta = t;
    }
  }
  ceres::GradientProblem problem(new Objective(fit, tau, m));
  ceres::GradientProblemSolver::Options so;
  so.logging_type = ceres::SILENT;
  so.max_num_iterations = options.max_iterations;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(so, problem, &theta, &summary);
  const NewPlaceScore held_after = ScoreEvents(held, theta, tau, m);
  const std::string counts = std::to_string(fit.size()) + " fitted and " +
                             std::to_string(held.size()) + " held-out events";
  if (!std::isfinite(theta) || (!held.empty() && held_after.mean_log_probability <=
                                                     r.held_out_before.mean_log_probability)) {
    r.message = "the fit did not raise the held-out objective (" + counts +
                "): new_node_dissimilarity kept";
    return r;
  }
  r.after = std::exp(theta);
  r.fit_after = ScoreEvents(fit, theta, tau, m);
  r.held_out_after = held_after;
  r.fitted = true;
  r.message = "new_node_dissimilarity from " + counts + " (" + summary.message + ")";
  return r;
}

}  // namespace fp
