#include "fp/calibration/calibration.h"

#include <ceres/autodiff_first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "quiet_solver.h"
#include "solver_outcome.h"

namespace fp {
namespace {

constexpr double kClampP = 1e-9;

template <typename T>
T Softplus(const T& x) {
  using std::exp;
  using std::log;
  // log(1 + e^x), without overflow for large x.
  return x > T(0) ? x + log(T(1) + exp(-x)) : log(T(1) + exp(x));
}

template <typename T>
T SmoothClamp01(const T& t, double k) {
  return (Softplus(T(k) * t) - Softplus(T(k) * (t - T(1)))) / T(k);
}

// Written for either sign so that exp never overflows: under autodiff a Jet of exp(−x) = inf
// has the derivative inf/inf = NaN, on which Ceres' line search aborts the process
// (docs/results.md "Calibration").
template <typename T>
T Sigmoid(const T& x) {
  using std::exp;
  if (x >= T(0)) return T(1) / (T(1) + exp(-x));
  const T e = exp(x);
  return e / (T(1) + e);
}

// Negative log-likelihood of standardised samples; parameters: p0, p1 (the ramp, below) and,
// when kParams == 4, a and b (max = σ(b), min = max · σ(a)).
template <int kParams>
struct NegativeLogLikelihood {
  const std::vector<double>* z;
  const std::vector<bool>* y;
  double fixed_min, fixed_max, k;
  double lo, hi;  // the standardised values' range

  template <typename T>
  bool operator()(const T* p, T* cost) const {
    using std::exp;
    using std::log;
    // The ramp inside the data's range [lo, hi]: low = lo + (hi − lo) σ(p0), high = low +
    // (hi − low) σ(p1), so lo < low < high < hi.
    const T low = T(lo) + T(hi - lo) * Sigmoid(p[0]);
    T width = (T(hi) - low) * Sigmoid(p[1]);
    // σ underflows to 0 far out; a ramp of no width would divide by zero below.
    if (width < T(1e-12 * (hi - lo))) width = T(1e-12 * (hi - lo));
    T max_u = T(fixed_max), min_u = T(fixed_min);
    if constexpr (kParams == 4) {
      max_u = Sigmoid(p[3]);
      min_u = max_u * Sigmoid(p[2]);
    }
    T sum = T(0);
    for (std::size_t i = 0; i < z->size(); ++i) {
      const T t = (T((*z)[i]) - low) / width;
      T u = min_u + (max_u - min_u) * SmoothClamp01(t, k);
      if (u < T(kClampP)) u = T(kClampP);
      if (u > T(1.0 - kClampP)) u = T(1.0 - kClampP);
      sum -= (*y)[i] ? log(u) : log(T(1) - u);
    }
    *cost = sum / T(static_cast<double>(z->size()));
    return true;
  }
};

double Logit(double p) {
  p = std::clamp(p, 1e-6, 1.0 - 1e-6);
  return std::log(p / (1.0 - p));
}

}  // namespace

double LogLikelihood(const std::vector<ReobservationSample>& samples, const UncertaintyBounds& b) {
  double ll = 0.0;
  for (const auto& s : samples) {
    const double u = std::clamp(b.Evaluate(s.value), kClampP, 1.0 - kClampP);
    ll += s.reobserved ? std::log(u) : std::log(1.0 - u);
  }
  return ll;
}

std::vector<ReliabilityBin> Reliability(const std::vector<ReobservationSample>& samples,
                                        const UncertaintyBounds& b, int bins) {
  const int n = b.max_u > b.min_u ? std::max(bins, 1) : 1;
  std::vector<ReliabilityBin> out(static_cast<std::size_t>(n));
  const double width = (b.max_u - b.min_u) / n;
  for (int i = 0; i < n; ++i) {
    out[i].u_low = b.min_u + i * width;
    out[i].u_high = i + 1 == n ? b.max_u : b.min_u + (i + 1) * width;
  }
  std::vector<int> hits(static_cast<std::size_t>(n), 0);
  std::vector<double> predicted(static_cast<std::size_t>(n), 0.0);
  for (const auto& s : samples) {
    const double u = b.Evaluate(s.value);
    int i = width > 0 ? static_cast<int>((u - b.min_u) / width) : 0;
    i = std::clamp(i, 0, n - 1);
    ++out[i].samples;
    hits[i] += s.reobserved ? 1 : 0;
    predicted[i] += u;
  }
  for (int i = 0; i < n; ++i) {
    if (out[i].samples > 0) {
      out[i].observed_rate = static_cast<double>(hits[i]) / out[i].samples;
      out[i].mean_predicted = predicted[i] / out[i].samples;
    }
  }
  return out;
}

namespace {

// The samples standardised by their mean and (population) standard deviation: z the values,
// y whether each was re-observed. z and y are empty when sd is not > 0.
struct Standardised {
  double mean = 0.0;
  double sd = 0.0;
  double lo = 0.0, hi = 0.0;  // the range of z
  std::vector<double> z;
  std::vector<bool> y;
};

Standardised Standardise(const std::vector<ReobservationSample>& samples) {
  const int n = static_cast<int>(samples.size());
  Standardised d;
  for (const auto& s : samples) d.mean += s.value;
  d.mean /= n;
  double var = 0.0;
  for (const auto& s : samples) var += (s.value - d.mean) * (s.value - d.mean);
  d.sd = std::sqrt(var / n);
  if (!(d.sd > 0.0)) return d;
  for (const auto& s : samples) {
    d.z.push_back((s.value - d.mean) / d.sd);
    d.y.push_back(s.reobserved);
  }
  d.lo = *std::min_element(d.z.begin(), d.z.end());
  d.hi = *std::max_element(d.z.begin(), d.z.end());
  return d;
}

// The likelihood has local optima (a ramp can also run out of the data's range), so the solve
// starts from the base bounds and from three pairs of quantiles (standardised low, high).
std::vector<std::pair<double, double>> StartingRamps(const Standardised& d,
                                                     const UncertaintyBounds& base) {
  std::vector<double> sorted = d.z;
  std::sort(sorted.begin(), sorted.end());
  const auto q = [&](double f) {
    return sorted[static_cast<std::size_t>(f * (sorted.size() - 1))];
  };
  return {{(base.low_bound - d.mean) / d.sd, (base.high_bound - d.mean) / d.sd},
          {q(0.1), q(0.5)},
          {q(0.25), q(0.75)},
          {q(0.5), q(0.9)}};
}

// The re-observation rates of the lowest and of the highest fifth of the samples by value.
std::pair<double, double> FifthRates(const Standardised& d) {
  double rate_low = 0.0, rate_high = 0.0;
  std::vector<std::pair<double, bool>> by_value;
  for (std::size_t i = 0; i < d.z.size(); ++i) by_value.emplace_back(d.z[i], d.y[i]);
  std::sort(by_value.begin(), by_value.end());
  const std::size_t fifth = std::max<std::size_t>(1, by_value.size() / 5);
  for (std::size_t i = 0; i < fifth; ++i) {
    rate_low += by_value[i].second;
    rate_high += by_value[by_value.size() - 1 - i].second;
  }
  rate_low /= fifth;
  rate_high /= fifth;
  return {rate_low, rate_high};
}

// Minimises the negative log-likelihood from parameters `p` (the ramp's p0, p1, and with
// fit_min_max logit(min / max), logit(max)) with the smooth clamp sharpened step by step.
void SolveSharpening(const Standardised& d, const UncertaintyBounds& base, bool fit_min_max,
                     const ceres::GradientProblemSolver::Options& so, std::vector<double>& p,
                     ceres::GradientProblemSolver::Summary& summary) {
  for (double k : {4.0, 16.0, 64.0}) {
    if (fit_min_max) {
      ceres::GradientProblem problem(
          new ceres::AutoDiffFirstOrderFunction<NegativeLogLikelihood<4>, 4>(
              new NegativeLogLikelihood<4>{&d.z, &d.y, base.min_u, base.max_u, k, d.lo, d.hi}));
      ceres::Solve(so, problem, p.data(), &summary);
    } else {
      ceres::GradientProblem problem(
          new ceres::AutoDiffFirstOrderFunction<NegativeLogLikelihood<2>, 2>(
              new NegativeLogLikelihood<2>{&d.z, &d.y, base.min_u, base.max_u, k, d.lo, d.hi}));
      ceres::Solve(so, problem, p.data(), &summary);
    }
  }
}

// The bounds of solved parameters `p`, back in the samples' units.
UncertaintyBounds BoundsOf(const std::vector<double>& p, const Standardised& d,
                           const UncertaintyBounds& base, bool fit_min_max) {
  UncertaintyBounds candidate = base;
  const double low = d.lo + (d.hi - d.lo) * Sigmoid(p[0]);
  const double high = low + (d.hi - low) * Sigmoid(p[1]);
  candidate.low_bound = d.mean + d.sd * low;
  candidate.high_bound = d.mean + d.sd * high;
  if (fit_min_max) {
    candidate.max_u = 1.0 / (1.0 + std::exp(-p[3]));
    candidate.min_u = candidate.max_u / (1.0 + std::exp(-p[2]));
  }
  return candidate;
}

struct BestFit {
  std::optional<UncertaintyBounds> bounds;  // none if no start ended in the valid range
  std::string report;  // the solver's brief report of the best start's last solve
};

// Solves from every starting ramp and keeps the best exact (hinged) likelihood.
BestFit FitFromStarts(const std::vector<ReobservationSample>& samples, const Standardised& d,
                      const UncertaintyBounds& base, const CalibrationOptions& options) {
  const std::vector<std::pair<double, double>> starts = StartingRamps(d, base);
  const auto [rate_low, rate_high] = FifthRates(d);
  ceres::GradientProblemSolver::Options so;
  so.max_num_iterations = 200;
  so.logging_type = ceres::SILENT;
  QuietSolverLog();
  ceres::GradientProblemSolver::Summary summary;
  BestFit best;
  double best_ll = -std::numeric_limits<double>::infinity();
  for (auto [low, high] : starts) {
    if (!std::isfinite(low) || !std::isfinite(high)) continue;
    // A start outside the data's range (the base bounds may be) is pulled into it.
    const double span = d.hi - d.lo;
    low = std::clamp(low, d.lo + 0.01 * span, d.hi - 0.02 * span);
    high = std::clamp(high, low + 0.01 * span, d.hi - 0.01 * span);
    std::vector<double> p = {Logit((low - d.lo) / span), Logit((high - low) / (d.hi - low)), 0.0,
                             0.0};
    if (options.fit_min_max) {
      // min and max start at the re-observation rates of the lowest and highest fifth.
      p[3] = Logit(std::max(rate_high, rate_low));
      p[2] = Logit(std::min(rate_low, rate_high) / std::max({rate_high, rate_low, 1e-6}));
    }
    SolveSharpening(d, base, options.fit_min_max, so, p, summary);
    const UncertaintyBounds candidate = BoundsOf(p, d, base, options.fit_min_max);
    if (!candidate.IsValid()) continue;
    const double ll = LogLikelihood(samples, candidate);
    if (ll > best_ll) {
      best_ll = ll;
      best.bounds = candidate;
      best.report = std::to_string(summary.iterations.empty() ? 0 : summary.iterations.size() - 1) +
                    " iterations, " + SolverOutcome(summary);
    }
  }
  return best;
}

}  // namespace

TypeCalibration CalibrateType(FeatureType type, const std::vector<ReobservationSample>& samples,
                              const UncertaintyBounds& base, const CalibrationOptions& options) {
  TypeCalibration c;
  c.type = type;
  c.samples = static_cast<int>(samples.size());
  for (const auto& s : samples) c.reobserved += s.reobserved ? 1 : 0;
  c.before = c.after = base;
  c.log_likelihood_before = c.log_likelihood_after = LogLikelihood(samples, base);
  c.reliability_before = c.reliability_after = Reliability(samples, base, options.reliability_bins);
  const std::string name(TypeName(type));
  if (c.samples < options.min_samples) {
    c.message = name + ": " + std::to_string(c.samples) + " samples (need " +
                std::to_string(options.min_samples) + "): defaults kept";
    return c;
  }
  if (c.reobserved == 0 || c.reobserved == c.samples) {
    c.message = name + ": " + (c.reobserved == 0 ? "no sample was" : "every sample was") +
                " re-observed, the likelihood has no maximum: defaults kept";
    return c;
  }
  const Standardised d = Standardise(samples);
  if (!d.z.empty()) {
    c.value_min = d.mean + d.sd * d.lo;
    c.value_max = d.mean + d.sd * d.hi;
  }
  if (!(d.sd > 0.0)) {
    c.message = name + ": every sample has the same value: defaults kept";
    return c;
  }
  const BestFit best = FitFromStarts(samples, d, base, options);
  if (!best.bounds) {
    c.message = name + ": the fit left the valid range: defaults kept";
    return c;
  }
  const UncertaintyBounds fit = *best.bounds;
  c.after = fit;
  c.fitted = true;
  c.log_likelihood_after = LogLikelihood(samples, fit);
  c.reliability_after = Reliability(samples, fit, options.reliability_bins);
  c.message = name + ": fitted; " + best.report;
  return c;
}

UncertaintyModel Calibrate(const std::vector<ReobservationSample>& samples,
                           const UncertaintyModel& base, const CalibrationOptions& options,
                           std::vector<TypeCalibration>* per_type) {
  UncertaintyModel out = base;
  const FeatureType types[] = {FeatureType::kVerticalEdge, FeatureType::kHue, FeatureType::kCorner};
  for (FeatureType t : types) {
    std::vector<ReobservationSample> mine;
    for (const auto& s : samples) {
      if (BoundsType(s.type) == t) mine.push_back(s);
    }
    TypeCalibration c = CalibrateType(t, mine, *base.BoundsFor(t), options);
    *out.BoundsFor(t) = c.after;
    if (per_type) per_type->push_back(std::move(c));
  }
  return out;
}

void ScoreHeldOut(const std::vector<ReobservationSample>& held_out,
                  std::vector<TypeCalibration>& per_type) {
  for (TypeCalibration& c : per_type) {
    std::vector<ReobservationSample> mine;
    for (const auto& s : held_out) {
      if (BoundsType(s.type) == c.type) mine.push_back(s);
    }
    c.held_out_samples = static_cast<int>(mine.size());
    c.held_out_log_likelihood_before = LogLikelihood(mine, c.before);
    c.held_out_log_likelihood_after = LogLikelihood(mine, c.after);
  }
}

}  // namespace fp
