#include "fp/calibration/colour_weight_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "fp/common/error.h"

namespace fp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The upper median of the finite values; 0 when there are none (as FusedRanker's).
double Median(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// The photos taking part (all labelled ones, or those but one for cross-validation), by place.
struct PhotoSet {
  std::vector<std::size_t> photos;
  std::vector<int> place;  ///< per photo index (into the whole list): its place, or -1
  int places = 0;
};

// Query q's two terms over the other photos of the set, each divided by its median over them.
struct QueryTerms {
  std::size_t photo = 0;
  std::vector<std::size_t> references;  ///< the set's other photos
  std::vector<double> order, colour;    ///< per reference, scaled
};

std::vector<QueryTerms> TermsOf(const std::vector<std::vector<double>>& order,
                                const std::vector<std::vector<double>>& colour,
                                const PhotoSet& set) {
  std::vector<int> count(static_cast<std::size_t>(set.places), 0);
  for (std::size_t i : set.photos) ++count[static_cast<std::size_t>(set.place[i])];
  std::vector<QueryTerms> out;
  for (std::size_t q : set.photos) {
    if (count[static_cast<std::size_t>(set.place[q])] < 2) continue;  // a distractor only
    QueryTerms t;
    t.photo = q;
    for (std::size_t r : set.photos) {
      if (r == q) continue;
      t.references.push_back(r);
      t.order.push_back(order[q][r]);
      t.colour.push_back(colour[q][r]);
    }
    // A median of 0 leaves that term unscaled, as FusedRanker does.
    for (std::vector<double>* term : {&t.order, &t.colour}) {
      const double m = Median(*term);
      if (m > 0.0) {
        for (double& v : *term) v /= m;
      }
    }
    out.push_back(std::move(t));
  }
  return out;
}

// One query's figures at weight w: E(q) (the file comment) and whether its place is first
// against all the other photos.
struct QueryScore {
  double expected = 0.0;
  bool first = false;
};

QueryScore Score(const QueryTerms& t, const PhotoSet& set, int places, double w) {
  const int own = set.place[t.photo];
  std::vector<double> cost(t.references.size());
  for (std::size_t k = 0; k < cost.size(); ++k) {
    const double a = t.order[k], b = t.colour[k];
    cost[k] = std::isfinite(a) && std::isfinite(b) ? (1.0 - w) * a + w * b : kInf;
  }
  // Each other place's costs, sorted, to count how many of its photos cost more than a value.
  std::vector<std::vector<double>> by_place(static_cast<std::size_t>(places));
  std::vector<double> own_costs;
  double best_own = kInf, best_other = kInf;
  for (std::size_t k = 0; k < cost.size(); ++k) {
    const int p = set.place[t.references[k]];
    if (p == own) {
      own_costs.push_back(cost[k]);
      best_own = std::min(best_own, cost[k]);
    } else {
      by_place[static_cast<std::size_t>(p)].push_back(cost[k]);
      best_other = std::min(best_other, cost[k]);
    }
  }
  for (auto& v : by_place) std::sort(v.begin(), v.end());
  QueryScore s;
  s.first = best_own < best_other;
  for (const double c : own_costs) {
    double recognised = std::isfinite(c) ? 1.0 : 0.0;
    for (std::size_t p = 0; p < by_place.size() && recognised > 0.0; ++p) {
      const auto& v = by_place[p];
      if (v.empty()) continue;
      const auto above = v.end() - std::upper_bound(v.begin(), v.end(), c);
      recognised *= static_cast<double>(above) / static_cast<double>(v.size());
    }
    s.expected += recognised;
  }
  s.expected /= static_cast<double>(own_costs.size());
  return s;
}

std::vector<double> Grid(double step) {
  std::vector<double> weights;
  const int n = static_cast<int>(std::floor(1.0 / step + 1e-9));
  // Rounded so that 3 · 0.05 is 0.15 in the reports, not 0.15000000000000002.
  for (int i = 0; i <= n; ++i) weights.push_back(std::min(1.0, std::round(i * step * 1e12) / 1e12));
  if (weights.back() < 1.0) weights.push_back(1.0);
  return weights;
}

// The candidates' figures over the queries of `terms`.
std::vector<ColourWeightCandidate> Candidates(const std::vector<QueryTerms>& terms,
                                              const PhotoSet& set,
                                              const std::vector<double>& grid) {
  std::vector<ColourWeightCandidate> out;
  for (const double w : grid) {
    ColourWeightCandidate c;
    c.weight = w;
    for (const QueryTerms& t : terms) {
      const QueryScore s = Score(t, set, set.places, w);
      c.first_per_label += s.expected;
      c.leave_one_out += s.first ? 1.0 : 0.0;
    }
    if (!terms.empty()) {
      c.first_per_label /= static_cast<double>(terms.size());
      c.leave_one_out /= static_cast<double>(terms.size());
    }
    out.push_back(c);
  }
  return out;
}

// The middle of the widest run of candidates at the best objective (the file comment).
std::size_t Kept(const std::vector<ColourWeightCandidate>& candidates) {
  double best = -1.0;
  for (const auto& c : candidates) best = std::max(best, c.first_per_label);
  // Equal up to rounding: the objective is a mean of products of counts.
  const auto at_best = [&](std::size_t i) { return candidates[i].first_per_label >= best - 1e-12; };
  std::size_t run_start = 0, run_length = 0;
  for (std::size_t i = 0; i < candidates.size();) {
    if (!at_best(i)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < candidates.size() && at_best(j + 1)) ++j;
    if (j - i + 1 > run_length) run_start = i, run_length = j - i + 1;
    i = j + 1;
  }
  return run_start + (run_length - 1) / 2;
}

PhotoSet SetOf(const std::vector<std::string>& labels, std::size_t without) {
  PhotoSet set;
  set.place.assign(labels.size(), -1);
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].empty() || i == without) continue;
    const auto it = index.emplace(labels[i], static_cast<int>(index.size())).first;
    set.place[i] = it->second;
    set.photos.push_back(i);
  }
  set.places = static_cast<int>(index.size());
  return set;
}

}  // namespace

ColourWeightFit FitColourWeight(const std::vector<std::vector<double>>& order,
                                const std::vector<std::vector<double>>& colour,
                                const std::vector<std::string>& labels,
                                const ColourWeightFitOptions& options) {
  const std::size_t n = labels.size();
  const auto square = [n](const std::vector<std::vector<double>>& m) {
    return m.size() == n && std::all_of(m.begin(), m.end(), [n](const std::vector<double>& row) {
             return row.size() == n;
           });
  };
  if (!square(order) || !square(colour)) {
    throw Error("colour weight fit: the cost matrices must be one row and column per photo");
  }
  if (!(options.step > 0.0 && options.step <= 1.0)) {
    char text[64];
    std::snprintf(text, sizeof(text), "%g", options.step);
    throw Error(std::string("colour weight fit: step ") + text + " is not in (0, 1]");
  }
  const PhotoSet all = SetOf(labels, n);
  const std::vector<QueryTerms> terms = TermsOf(order, colour, all);
  if (terms.empty()) {
    throw Error("colour weight fit: no place has two photos, so no photo can be recognised");
  }
  const std::vector<double> grid = Grid(options.step);
  ColourWeightFit fit;
  fit.photos = all.photos.size();
  fit.places = static_cast<std::size_t>(all.places);
  fit.queries = terms.size();
  fit.candidates = Candidates(terms, all, grid);
  fit.kept = Kept(fit.candidates);
  // Cross-validated: each query's weight fitted without it, then that query scored with it.
  double expected = 0.0, first = 0.0;
  fit.cross_validated_weight_min = 1.0;
  fit.cross_validated_weight_max = 0.0;
  for (const QueryTerms& t : terms) {
    const PhotoSet without = SetOf(labels, t.photo);
    const std::vector<QueryTerms> others = TermsOf(order, colour, without);
    if (others.empty()) continue;  // the only place with two photos was this one's
    const double w = grid[Kept(Candidates(others, without, grid))];
    const QueryScore s = Score(t, all, all.places, w);
    expected += s.expected;
    first += s.first ? 1.0 : 0.0;
    ++fit.cross_validated_queries;
    fit.cross_validated_weight_min = std::min(fit.cross_validated_weight_min, w);
    fit.cross_validated_weight_max = std::max(fit.cross_validated_weight_max, w);
  }
  if (fit.cross_validated_queries > 0) {
    fit.cross_validated_first_per_label = expected / fit.cross_validated_queries;
    fit.cross_validated_leave_one_out = first / fit.cross_validated_queries;
  } else {
    fit.cross_validated_weight_min = fit.cross_validated_weight_max = fit.weight();
  }
  return fit;
}

}  // namespace fp
