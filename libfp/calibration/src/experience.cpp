#include "fp/calibration/experience.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>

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
            std::size_t revisit, std::vector<ReobservationSample>& out) {
  const MatchResult m = ga.Match(pass, next);
  for (const AlignedPair& p : m.path) {
    if (p.reference < 0) continue;
    const Feature& f = pass.features[static_cast<std::size_t>(p.reference)];
    if (!HasBounds(f.symbol)) continue;
    const bool again =
        p.query >= 0 && next.features[static_cast<std::size_t>(p.query)].symbol == f.symbol;
    out.push_back({f.type(), f.value, again, revisit});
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
      if (it != last.end()) Record(ga, sequence[it->second], sequence[i], i, out);
      last[label] = i;
    }
    return out;
  }
  // By pose: the next pass of fingerprint i is the first later fingerprint, at least
  // min_frames_apart away in the sequence, within the radius.
  bool any_pose = false;
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const auto& a = sequence[i].pose;
    if (!a) continue;
    any_pose = true;
    for (std::size_t j = i + static_cast<std::size_t>(o.min_frames_apart) + 1; j < sequence.size();
         ++j) {
      const auto& b = sequence[j].pose;
      if (b && std::hypot(a->x - b->x, a->y - b->y) <= o.same_place_radius) {
        Record(ga, sequence[i], sequence[j], j, out);
        break;
      }
    }
  }
  if (!any_pose && !sequence.empty()) {
    throw Error("experience by pose: no fingerprint has a pose (no truth and no odometry)");
  }
  return out;
}

void HoldOut(const std::vector<ReobservationSample>& samples, double fraction,
             std::vector<ReobservationSample>& fit, std::vector<ReobservationSample>& held_out) {
  fit.clear();
  held_out.clear();
  std::set<std::size_t> revisits;
  for (const auto& s : samples) revisits.insert(s.revisit);
  const auto kept = static_cast<std::size_t>(
      std::ceil(std::clamp(fraction, 0.0, 1.0) * static_cast<double>(revisits.size())));
  // The first revisit held out; every sample of it or later is.
  std::size_t first_held = std::numeric_limits<std::size_t>::max();
  if (kept > 0) first_held = *std::prev(revisits.end(), static_cast<std::ptrdiff_t>(kept));
  for (const auto& s : samples) (s.revisit >= first_held ? held_out : fit).push_back(s);
}

std::vector<std::string> PlacesByPose(const std::vector<Fingerprint>& sequence, double radius) {
  std::vector<std::string> out(sequence.size());
  std::vector<std::size_t> firsts;
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    const auto& a = sequence[i].pose;
    if (!a) continue;
    double best = radius;
    int place = -1;
    for (std::size_t k = 0; k < firsts.size(); ++k) {
      const auto& b = *sequence[firsts[k]].pose;
      const double d = std::hypot(a->x - b.x, a->y - b.y);
      if (d <= best) best = d, place = static_cast<int>(k);
    }
    if (place < 0) {
      place = static_cast<int>(firsts.size());
      firsts.push_back(i);
    }
    out[i] = "place_" + std::to_string(place);
  }
  return out;
}

Fingerprint RecomputedUncertainty(const Fingerprint& f, const UncertaintyModel& before,
                                  const UncertaintyModel& after) {
  Fingerprint out = f;
  for (Feature& x : out.features) {
    switch (x.type()) {
      case FeatureType::kVerticalEdge:
      case FeatureType::kHue:
      case FeatureType::kCorner:
      case FeatureType::kSegmentEnd:
        x.u = after.ForFeature(x.symbol, x.value);
        break;
      case FeatureType::kVirtual:
        x.u = std::clamp(
            x.u + 0.5 * (after.ForFeature('c', x.value) - before.ForFeature('c', x.value)), 0.0,
            1.0);
        break;
      default:
        break;
    }
  }
  return out;
}

}  // namespace fp
