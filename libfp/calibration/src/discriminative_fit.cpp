#include "fp/calibration/discriminative_fit.h"

#include <ceres/first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/iteration_callback.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <future>
#include <iterator>
#include <limits>
#include <map>

#include "fp/calibration/experience.h"
#include "fp/evaluation/recognition_protocol.h"
#include "fp/matching/global_alignment.h"
#include "fp/matching/heading_window.h"
#include "quiet_solver.h"
#include "solver_outcome.h"

namespace fp {
namespace {

double Sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}
double Logit(double p) {
  p = std::clamp(p, 1e-4, 1.0 - 1e-4);
  return std::log(p / (1.0 - p));
}

// One fitted type: its bounds move inside [lo, hi], the range of its values.
struct TypeRange {
  FeatureType type;
  const char* prefix;
  double lo, hi;
};

// The costs the fit moves (each as its logarithm), τ among them; the cross-modality cost is the
// unit. Every parameter costs a full evaluation per gradient, so only those that pay are here; the
// appearance, virtual-partial, segment-end and hue-step costs do not raise Table 1
// (docs/results.md "Calibration"). A cost whose key has a bounded range (τ: cost_model.cpp) is
// clamped into it: the solver's trial steps may go anywhere, and a value the INI would refuse
// must not be tried (Validate throws) nor written.
struct FittedCost {
  const char* key;
  double CostOptions::*member;
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();  ///< the key's range
};
const FittedCost kFittedCosts[] = {
    {"occlusion_cost", &CostOptions::occlusion_cost},
    {"same_modality_cost", &CostOptions::same_modality_cost},
    {"probability_temperature", &CostOptions::probability_temperature, 1e-3, 1e3},
};

// The layout of the solver's parameter vector: three per fitted type (low, high, min), then
// the log of each fitted cost.
class Layout {
 public:
  explicit Layout(const std::vector<TypeRange>& types) : types_(types) {}

  int size() const { return static_cast<int>(3 * types_.size() + std::size(kFittedCosts)); }

  std::vector<double> From(const MatchingParameters& m) const {
    std::vector<double> p;
    for (const TypeRange& t : types_) {
      const UncertaintyBounds& b = *m.uncertainty.BoundsFor(t.type);
      const double span = t.hi - t.lo;
      const double low = std::clamp(b.low_bound, t.lo + 0.01 * span, t.hi - 0.02 * span);
      const double high = std::clamp(b.high_bound, low + 0.01 * span, t.hi - 0.01 * span);
      p.push_back(Logit((low - t.lo) / span));
      p.push_back(Logit((high - low) / (t.hi - low)));
      p.push_back(Logit(b.max_u > 0 ? b.min_u / b.max_u : 0.5));
    }
    for (const FittedCost& c : kFittedCosts) {
      p.push_back(std::log(std::max(m.costs.*c.member, 1e-3)));
    }
    return p;
  }

  MatchingParameters To(const double* p, const MatchingParameters& base) const {
    MatchingParameters m = base;
    int i = 0;
    for (const TypeRange& t : types_) {
      UncertaintyBounds& b = *m.uncertainty.BoundsFor(t.type);
      b.low_bound = t.lo + (t.hi - t.lo) * Sigmoid(p[i]);
      b.high_bound = b.low_bound + (t.hi - b.low_bound) * Sigmoid(p[i + 1]);
      b.min_u = b.max_u * Sigmoid(p[i + 2]);
      i += 3;
    }
    for (const FittedCost& c : kFittedCosts) {
      m.costs.*c.member = std::clamp(std::exp(p[i++]), c.lo, c.hi);
    }
    return m;
  }

  std::vector<std::pair<std::string, std::string>> Keys() const {
    std::vector<std::pair<std::string, std::string>> keys;
    for (const TypeRange& t : types_) {
      for (const char* k : {"_low_bound", "_high_bound", "_min"}) {
        keys.emplace_back(UncertaintyModel::kSection, std::string(t.prefix) + k);
      }
    }
    for (const FittedCost& c : kFittedCosts) keys.emplace_back(CostOptions::kSection, c.key);
    return keys;
  }

 private:
  std::vector<TypeRange> types_;
};

// The Table 1 protocol over a drive (SplitFirstPerLabel, recognition_protocol.h): references
// (the first fingerprint of each place) and queries (each later fingerprint of a place, here
// those at positions from `from` to `to`), by position in the sequence, and whether the heading
// is known (radians; unset: all rotations).
struct Protocol {
  std::vector<std::size_t> references;  // one per place
  std::vector<std::size_t> queries;
  std::vector<int> own;  // per query: the index of its place in references
  std::optional<double> heading_window;
};

Protocol MakeProtocol(const std::vector<std::string>& place_of, std::size_t from, std::size_t to,
                      std::optional<double> heading_window) {
  const FirstPerLabelSplit split = SplitFirstPerLabel(place_of);
  Protocol p;
  p.heading_window = heading_window;
  p.references = split.references;
  for (std::size_t k = 0; k < split.queries.size(); ++k) {
    if (split.queries[k] < from || split.queries[k] >= to) continue;
    p.queries.push_back(split.queries[k]);
    p.own.push_back(split.own[k]);
  }
  return p;
}

// At most `n` of the protocol's queries, evenly spread (the drive's neighbouring frames are
// alike, so spreading loses less than it saves).
Protocol Thin(Protocol p, int n) {
  if (n <= 0 || static_cast<int>(p.queries.size()) <= n) return p;
  Protocol out;
  out.references = p.references;
  out.heading_window = p.heading_window;
  for (int k = 0; k < n; ++k) {
    const std::size_t i =
        static_cast<std::size_t>(k) * p.queries.size() / static_cast<std::size_t>(n);
    out.queries.push_back(p.queries[i]);
    out.own.push_back(p.own[i]);
  }
  return out;
}

// The rotation of each (query, reference) pair, row by query: a solver step changes the costs
// a little, and the best rotation of a pair rarely, so within one iteration the costs are taken
// at the rotations found at its start — O(m·n) per pair instead of O(m·n²) (global_alignment.h).
// kNoRotation: no rotation within the heading window (cost +inf).
using Rotations = std::vector<int>;
constexpr int kNoRotation = -1;

// The score of `m` on `protocol`. With `fixed`, every pair's cost is taken at its rotation
// there; otherwise at its best rotation, which `found` (when given) receives.
RecognitionScore Score(const std::vector<Fingerprint>& sequence, const Protocol& protocol,
                       const UncertaintyModel& extracted_with, const MatchingParameters& m,
                       const Rotations* fixed = nullptr, Rotations* found = nullptr) {
  RecognitionScore s;
  if (protocol.queries.empty() || protocol.references.size() < 2) return s;
  const GlobalAlignment ga(CostModel(m.costs), true);
  std::map<std::size_t, Fingerprint> reweighted;
  const auto get = [&](std::size_t i) -> const Fingerprint& {
    auto it = reweighted.find(i);
    if (it == reweighted.end()) {
      it = reweighted.emplace(i, RecomputedUncertainty(sequence[i], extracted_with, m.uncertainty))
               .first;
    }
    return it->second;
  };
  const double tau = m.costs.probability_temperature;
  const double inf = std::numeric_limits<double>::infinity();
  if (found) found->assign(protocol.queries.size() * protocol.references.size(), 0);
  std::vector<double> cost(protocol.references.size());
  int scored = 0;  // queries whose own place has a finite cost
  for (std::size_t q = 0; q < protocol.queries.size(); ++q) {
    const Fingerprint& query = get(protocol.queries[q]);
    for (std::size_t r = 0; r < protocol.references.size(); ++r) {
      const Fingerprint& reference = get(protocol.references[r]);
      const std::size_t pair = q * protocol.references.size() + r;
      // The heading is known when both have a pose; an empty query has no rotation to choose.
      const bool windowed =
          protocol.heading_window && !query.empty() && query.pose && reference.pose;
      if (fixed) {
        const int k = (*fixed)[pair];
        cost[r] = k == kNoRotation ? inf
                  : query.empty()  ? ga.Cost(reference, query)
                                   : ga.CostAtRotation(reference, query, k);
      } else if (windowed) {
        const MatchResult match = MatchWithinHeading(
            ga, reference, query, query.pose->phi - reference.pose->phi, *protocol.heading_window);
        cost[r] = match.cost;
        if (found) (*found)[pair] = std::isfinite(match.cost) ? match.rotation : kNoRotation;
      } else if (found) {
        const MatchResult match = ga.Match(reference, query);
        cost[r] = match.cost;
        (*found)[pair] = match.rotation;
      } else {
        cost[r] = ga.Cost(reference, query);
      }
    }
    const double own = cost[static_cast<std::size_t>(protocol.own[q])];
    if (!std::isfinite(own)) continue;  // wrong whatever the parameters: not in the mean
    s.mean_log_probability +=
        OwnLogProbability(cost, static_cast<std::size_t>(protocol.own[q]), tau);
    s.top1 += RankedFirst(cost, static_cast<std::size_t>(protocol.own[q])) ? 1.0 : 0.0;
    ++scored;
  }
  s.queries = static_cast<int>(protocol.queries.size());
  if (scored > 0) s.mean_log_probability /= scored;
  s.top1 /= s.queries;
  return s;
}

// −(mean log-probability of the own place) on the fitted queries, its gradient by forward
// differences (the evaluations split over two threads: each is a full set of alignments).
class Objective : public ceres::FirstOrderFunction {
 public:
  Objective(const std::vector<Fingerprint>& sequence, const Protocol& protocol,
            const UncertaintyModel& extracted_with, const MatchingParameters& base,
            const Layout& layout, double step)
      : sequence_(sequence),
        protocol_(protocol),
        extracted_with_(extracted_with),
        base_(base),
        layout_(layout),
        step_(step) {}

  int NumParameters() const override { return layout_.size(); }

  // At the cached rotations (found at `p` first when there are none yet).
  double Value(const double* p) const {
    if (rotations_.empty()) Refresh(p);
    return -Score(sequence_, protocol_, extracted_with_, layout_.To(p, base_), &rotations_)
                .mean_log_probability;
  }

  // The best rotations at `p` (once per solver iteration).
  void Refresh(const double* p) const {
    Score(sequence_, protocol_, extracted_with_, layout_.To(p, base_), nullptr, &rotations_);
  }

  bool Evaluate(const double* p, double* cost, double* gradient) const override {
    const int n = NumParameters();
    if (rotations_.empty()) Refresh(p);  // before the threads read them
    std::vector<double> values(static_cast<std::size_t>(gradient ? n + 1 : 1));
    const auto run = [&](int first, int stride) {
      for (int k = first; k < static_cast<int>(values.size()); k += stride) {
        std::vector<double> q(p, p + n);
        if (k > 0) q[static_cast<std::size_t>(k - 1)] += step_;
        values[static_cast<std::size_t>(k)] = Value(q.data());
      }
    };
    if (values.size() > 1) {
      // std::async, not std::thread: an exception of either half reaches the caller (a joinable
      // std::thread unwound by one would end the process), and the future waits for its half.
      auto other = std::async(std::launch::async, run, 1, 2);
      run(0, 2);
      other.get();
    } else {
      run(0, 1);
    }
    *cost = values[0];
    bool finite = std::isfinite(*cost);
    if (gradient) {
      for (int i = 0; i < n; ++i) {
        gradient[i] = (values[static_cast<std::size_t>(i + 1)] - *cost) / step_;
        finite = finite && std::isfinite(gradient[i]);
      }
    }
    // A NaN gradient reported as valid aborts Ceres' line search (calibration.cpp's Sigmoid);
    // reported as invalid, the search steps back.
    return finite;
  }

 private:
  const std::vector<Fingerprint>& sequence_;
  const Protocol& protocol_;
  const UncertaintyModel& extracted_with_;
  const MatchingParameters& base_;
  const Layout& layout_;
  double step_;
  mutable Rotations rotations_;
};

// After every iteration: the held-out objective; the best iteration's parameters are kept, and
// the solve stops when the held-out part has not improved for `patience` iterations.
class EarlyStopping : public ceres::IterationCallback {
 public:
  EarlyStopping(const std::vector<double>& live, std::function<double(const double*)> held_out,
                std::function<void(const double*)> refresh, int patience)
      : live_(live),
        held_out_(std::move(held_out)),
        refresh_(std::move(refresh)),
        patience_(patience) {
    best_ = live_;
    best_value_ = held_out_(live_.data());
  }

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration == 0) return ceres::SOLVER_CONTINUE;
    ++iterations_;  // counted over restarted solves
    refresh_(live_.data());
    const double v = held_out_(live_.data());
    if (v > best_value_) {
      best_value_ = v;
      best_ = live_;
      best_iteration_ = iterations_;
    } else if (iterations_ - best_iteration_ >= patience_) {
      stopped_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }

  const std::vector<double>& best() const { return best_; }
  int best_iteration() const { return best_iteration_; }
  int iterations() const { return iterations_; }
  bool stopped() const { return stopped_; }

 private:
  const std::vector<double>& live_;
  std::function<double(const double*)> held_out_;
  std::function<void(const double*)> refresh_;
  int patience_;
  std::vector<double> best_;
  double best_value_ = -std::numeric_limits<double>::infinity();
  int best_iteration_ = 0;
  int iterations_ = 0;
  bool stopped_ = false;
};

}  // namespace

RecognitionScore ScoreRecognition(const std::vector<Fingerprint>& sequence,
                                  const std::vector<std::string>& place_of, std::size_t from,
                                  std::size_t to, const UncertaintyModel& extracted_with,
                                  const MatchingParameters& parameters,
                                  std::optional<double> heading_window) {
  return Score(sequence, MakeProtocol(place_of, from, to, heading_window), extracted_with,
               parameters);
}

std::size_t MostRecognising(const std::vector<RecognitionCandidate>& candidates) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    if (candidates[i].held_out.top1 > candidates[best].held_out.top1) best = i;
  }
  return best;
}

DiscriminativeResult FitDiscriminatively(const std::vector<Fingerprint>& sequence,
                                         const std::vector<std::string>& place_of,
                                         std::size_t held_out_from,
                                         const UncertaintyModel& extracted_with,
                                         const MatchingParameters& base,
                                         const DiscriminativeOptions& options) {
  DiscriminativeResult r;
  r.before = r.after = base;
  const Protocol fit =
      Thin(MakeProtocol(place_of, 0, held_out_from, options.heading_window), options.max_queries);
  const Protocol held =
      Thin(MakeProtocol(place_of, held_out_from, sequence.size(), options.heading_window),
           options.max_queries);
  r.places = static_cast<int>(fit.references.size());
  r.fit_before = r.fit_after = Score(sequence, fit, extracted_with, base);
  r.held_out_before = r.held_out_after = Score(sequence, held, extracted_with, base);
  if (fit.references.size() < 2 || fit.queries.empty()) {
    r.message = "fewer than two places or no revisit: nothing fitted discriminatively";
    return r;
  }
  // The types with enough values, each within its values' range.
  std::vector<TypeRange> types;
  for (const auto& [type, prefix] :
       {std::pair{FeatureType::kVerticalEdge, "edge"}, std::pair{FeatureType::kHue, "hue"},
        std::pair{FeatureType::kCorner, "corner"}}) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    int n = 0;
    for (const Fingerprint& f : sequence) {
      for (const Feature& x : f.features) {
        FeatureType t = x.type();
        if (t == FeatureType::kSegmentEnd) t = FeatureType::kCorner;
        if (t != type) continue;
        lo = std::min(lo, x.value), hi = std::max(hi, x.value), ++n;
      }
    }
    if (n >= options.min_values && hi > lo) types.push_back({type, prefix, lo, hi});
  }
  const Layout layout(types);
  std::vector<double> p = layout.From(base);
  Objective* objective = new Objective(sequence, fit, extracted_with, base, layout, options.step);
  ceres::GradientProblem problem(objective);
  EarlyStopping stopping(
      p,
      [&](const double* q) {
        return held.queries.empty()
                   ? -objective->Value(q)
                   : Score(sequence, held, extracted_with, layout.To(q, base)).mean_log_probability;
      },
      [&](const double* q) { objective->Refresh(q); }, 4);
  ceres::GradientProblemSolver::Options so;
  so.logging_type = ceres::SILENT;
  QuietSolverLog();
  so.update_state_every_iteration = true;
  so.callbacks.push_back(&stopping);
  ceres::GradientProblemSolver::Summary summary;
  // The rotations refreshed every iteration change the function under L-BFGS, whose line
  // search then ends with a zero step: the solve is restarted from where it stopped (a fresh
  // curvature estimate) until early stopping, the iteration budget, or a solve without a step.
  for (int solve = 0; solve < 8 && !stopping.stopped(); ++solve) {
    so.max_num_iterations = options.max_iterations - stopping.iterations();
    if (so.max_num_iterations <= 0) break;
    const int before = stopping.iterations();
    ceres::Solve(so, problem, p.data(), &summary);
    if (stopping.iterations() == before) break;
  }
  r.iterations = stopping.iterations();
  r.best_iteration = stopping.best_iteration();
  if (stopping.best_iteration() == 0) {
    // No iteration did better on the held-out queries than the start: nothing learnt.
    r.message = "no iteration improved the held-out queries (" + std::to_string(r.iterations) +
                " tried): base kept";
    return r;
  }
  r.after = layout.To(stopping.best().data(), base);
  r.fit_after = Score(sequence, fit, extracted_with, r.after);
  r.held_out_after = Score(sequence, held, extracted_with, r.after);
  r.fitted_keys = layout.Keys();
  r.fitted = true;
  r.message = std::to_string(layout.size()) + " parameters, " + std::to_string(r.places) +
              " places, " + std::to_string(fit.queries.size()) + " fitted and " +
              std::to_string(held.queries.size()) + " held-out queries; kept iteration " +
              std::to_string(r.best_iteration) + " of " + std::to_string(r.iterations) + " (" +
              SolverOutcome(summary) + ")";
  return r;
}

}  // namespace fp
