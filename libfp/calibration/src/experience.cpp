#include "fp/calibration/experience.h"

#include <cmath>
#include <map>

#include "fp/common/error.h"
#include "fp/matching/global_alignment.h"

namespace fp {
namespace {

bool HasBounds(char symbol) {
  const FeatureType t = TypeOf(symbol);
  return t == FeatureType::kVerticalEdge || t == FeatureType::kHue || t == FeatureType::kCorner ||
         t == FeatureType::kSegmentEnd;
}

void Record(const GlobalAlignment& ga, const Fingerprint& pass, const Fingerprint& next,
            std::vector<ReobservationSample>& out) {
  const MatchResult m = ga.Match(pass, next);
  for (const AlignedPair& p : m.path) {
    if (p.reference < 0) continue;
    const Feature& f = pass.features[static_cast<std::size_t>(p.reference)];
    if (!HasBounds(f.symbol)) continue;
    const bool again =
        p.query >= 0 && next.features[static_cast<std::size_t>(p.query)].symbol == f.symbol;
    out.push_back({f.type(), f.value, again});
  }
}

}  // namespace

std::vector<ReobservationSample> CollectExperience(const std::vector<Fingerprint>& sequence,
                                                   const ExperienceOptions& o,
                                                   const CostOptions& costs) {
  const GlobalAlignment ga(CostModel(costs), true);
  std::vector<ReobservationSample> out;
  if (o.association == ExperienceOptions::Association::kByLabel) {
    std::map<std::string, std::size_t> last;
    for (std::size_t i = 0; i < sequence.size(); ++i) {
      const std::string& label = sequence[i].label;
      if (label.empty()) continue;
      const auto it = last.find(label);
      if (it != last.end()) Record(ga, sequence[it->second], sequence[i], out);
      last[label] = i;
    }
    return out;
  }
  // By pose: the next pass of fingerprint i is the first later fingerprint, at least
  // min_frames_apart away in the sequence, within the radius.
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const auto& a = sequence[i].pose;
    if (!a) throw Error("experience by pose: fingerprint '" + sequence[i].id + "' has no pose");
    for (std::size_t j = i + static_cast<std::size_t>(o.min_frames_apart) + 1; j < sequence.size();
         ++j) {
      const auto& b = sequence[j].pose;
      if (b && std::hypot(a->x - b->x, a->y - b->y) <= o.same_place_radius) {
        Record(ga, sequence[i], sequence[j], out);
        break;
      }
    }
  }
  return out;
}

}  // namespace fp
