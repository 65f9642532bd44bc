// Topological localization as a POMDP ⟨S, A, T, O⟩ (paper §5, after Cassandra, Kaelbling &
// Kurien 1996): the states are the map's nodes, an action is the odometry driven between two
// place events, and the belief is updated by
//   b'(s') ∝ O(o, s', a) · Σ_s T(s, a, s') · b(s).
// T: from node s the robot either stayed (driven distance 0) or drove along one of s's edges
// (driven distance = the edge's mean distance); each candidate is weighted by a Gaussian of
// the driven distance d_a, σ = odometry_sigma + odometry_sigma_relative · d_candidate, the
// weights are normalised per s, and a share `unmodelled_move_probability` of the mass is
// spread over all nodes (moves the map does not model; also what re-localizes a kidnapped
// robot). When no candidate explains the drive at all, T(s, a, ·) is uniform.
// O: the fingerprint likelihood exp(−cost/τ) (matcher.h) times P(place type), which is
// `place_type_agreement` when the observed type equals the node's, else its complement spread
// over the other types. Computed in log space, so large costs do not underflow.
#pragma once

#include <mrpt/config/CLoadableOptions.h>

#include <vector>

#include "fp/place.h"
#include "fp/topo_map.h"

namespace fp {

/// INI section [localization].
struct LocalizationOptions : public mrpt::config::CLoadableOptions {
  static constexpr const char* kSection = "localization";
  double unmodelled_move_probability = 0.05;
  double odometry_sigma = 0.5;           ///< metres
  double odometry_sigma_relative = 0.2;  ///< per metre of the candidate move
  double place_type_agreement = 0.8;
  /// Entropy threshold α (nats): the map is written only while H(b) < α.
  double entropy_threshold = 0.5;

  void Validate() const;
  void loadFromConfigFile(const mrpt::config::CConfigFileBase& source,
                          const std::string& section) override;
  void saveToConfigFile(mrpt::config::CConfigFileBase& target,
                        const std::string& section) const override;
};

/// H(p) = −Σ p log p (nats), with 0 log 0 = 0.
double Entropy(const std::vector<double>& belief);

/// The uniform belief over n nodes (global localization starts here).
std::vector<double> UniformBelief(std::size_t n);

/// Σ_s T(s, a, s') b(s) for every s', for a drive of `driven_distance` metres. `belief` has
/// one entry per map node.
std::vector<double> PredictBelief(const TopoMap& map, const std::vector<double>& belief,
                                  double driven_distance, const LocalizationOptions& options);

/// log P(observed type | node type) for one node.
double PlaceTypeLogLikelihood(PlaceType observed, PlaceType node,
                              const LocalizationOptions& options);

/// b'(s') ∝ exp(log_likelihood[s']) · prior[s'], normalised. If every product is 0 (the
/// prior excludes every node the observation allows), the normalised likelihood alone.
std::vector<double> UpdateBelief(const std::vector<double>& prior,
                                 const std::vector<double>& log_likelihood);

}  // namespace fp
