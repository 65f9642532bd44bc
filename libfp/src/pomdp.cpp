#include "fp/pomdp.h"

#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fp/error.h"
#include "fp/ini_value.h"

namespace fp {

void LocalizationOptions::Validate() const {
  const auto prob = [](const char* key, double v) {
    if (!(v >= 0.0 && v <= 1.0)) {
      throw Error(std::string("[localization] ") + key + "=" + std::to_string(v) +
                  ": must be in [0, 1]");
    }
  };
  prob("unmodelled_move_probability", unmodelled_move_probability);
  prob("place_type_agreement", place_type_agreement);
  if (!(odometry_sigma > 0.0)) {
    throw Error("[localization] odometry_sigma=" + std::to_string(odometry_sigma) +
                ": must be > 0");
  }
  if (!(odometry_sigma_relative >= 0.0)) {
    throw Error("[localization] odometry_sigma_relative must be >= 0");
  }
  if (!(entropy_threshold >= 0.0)) throw Error("[localization] entropy_threshold must be >= 0");
}

void LocalizationOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c,
                                             const std::string& s) {
  unmodelled_move_probability =
      c.read_double(s, "unmodelled_move_probability", unmodelled_move_probability);
  odometry_sigma = c.read_double(s, "odometry_sigma", odometry_sigma);
  odometry_sigma_relative = c.read_double(s, "odometry_sigma_relative", odometry_sigma_relative);
  place_type_agreement = c.read_double(s, "place_type_agreement", place_type_agreement);
  entropy_threshold = c.read_double(s, "entropy_threshold", entropy_threshold);
  Validate();
}

void LocalizationOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c,
                                           const std::string& s) const {
  WriteExactDouble(c, s, "unmodelled_move_probability", unmodelled_move_probability);
  WriteExactDouble(c, s, "odometry_sigma", odometry_sigma);
  WriteExactDouble(c, s, "odometry_sigma_relative", odometry_sigma_relative);
  WriteExactDouble(c, s, "place_type_agreement", place_type_agreement);
  WriteExactDouble(c, s, "entropy_threshold", entropy_threshold);
}

double Entropy(const std::vector<double>& belief) {
  double h = 0.0;
  for (double p : belief) {
    if (p > 0.0) h -= p * std::log(p);
  }
  return h;
}

std::vector<double> UniformBelief(std::size_t n) {
  return std::vector<double>(n, n ? 1.0 / static_cast<double>(n) : 0.0);
}

std::vector<double> PredictBelief(const TopoMap& map, const std::vector<double>& belief, double d,
                                  const LocalizationOptions& o) {
  const std::size_t n = map.size();
  if (belief.size() != n) throw Error("PredictBelief: belief size differs from the map's");
  std::vector<double> out(n, 0.0);
  if (n == 0) return out;
  const double eps = o.unmodelled_move_probability;
  const auto weight = [&](double candidate) {
    const double sigma = o.odometry_sigma + o.odometry_sigma_relative * candidate;
    const double z = (d - candidate) / sigma;
    return std::exp(-0.5 * z * z);
  };
  double uniform_mass = 0.0;
  std::vector<std::pair<int, double>> candidates;
  for (std::size_t s = 0; s < n; ++s) {
    const double b = belief[s];
    if (b <= 0.0) continue;
    candidates.clear();
    candidates.emplace_back(static_cast<int>(s), weight(0.0));
    for (std::size_t e : map.EdgesOf(static_cast<int>(s))) {
      const MapEdge& edge = map.edges()[e];
      const int other = edge.from == static_cast<int>(s) ? edge.to : edge.from;
      candidates.emplace_back(other, weight(edge.distance));
    }
    double total = 0.0;
    for (const auto& c : candidates) total += c.second;
    if (total < 1e-300) {  // nothing in the map explains this drive from s
      uniform_mass += b;
      continue;
    }
    for (const auto& c : candidates) out[c.first] += b * (1.0 - eps) * c.second / total;
    uniform_mass += b * eps;
  }
  for (double& p : out) p += uniform_mass / static_cast<double>(n);
  return out;
}

double PlaceTypeLogLikelihood(PlaceType observed, PlaceType node, const LocalizationOptions& o) {
  // "unknown" on either side tells nothing.
  if (observed == PlaceType::kUnknown || node == PlaceType::kUnknown) return 0.0;
  constexpr int kKnownTypes = 5;
  const double p = observed == node ? o.place_type_agreement
                                    : (1.0 - o.place_type_agreement) / (kKnownTypes - 1);
  return std::log(std::max(p, 1e-12));
}

std::vector<double> UpdateBelief(const std::vector<double>& prior,
                                 const std::vector<double>& log_likelihood) {
  if (prior.size() != log_likelihood.size()) {
    throw Error("UpdateBelief: prior and likelihood sizes differ");
  }
  const std::size_t n = prior.size();
  std::vector<double> out(n, 0.0);
  if (n == 0) return out;
  const double max_ll = *std::max_element(log_likelihood.begin(), log_likelihood.end());
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = prior[i] * std::exp(log_likelihood[i] - max_ll);
    total += out[i];
  }
  if (total <= 0.0) {
    for (std::size_t i = 0; i < n; ++i) out[i] = std::exp(log_likelihood[i] - max_ll);
    total = 0.0;
    for (double p : out) total += p;
  }
  for (double& p : out) p /= total;
  return out;
}

}  // namespace fp
