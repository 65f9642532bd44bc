#include "fp/slam/fingerprint_update.h"

#include <algorithm>
#include <cmath>

#include "fp/common/error.h"

namespace fp {

const OptionTable<MapUpdateOptions>& MapUpdateOptions::Table() {
  using O = MapUpdateOptions;
  static const OptionTable<O> table{{
      RealKey("unseen_u_decrease", &O::unseen_u_decrease, Interval('[', 0, 1, ']')),
      RealKey("min_u", &O::min_u, Interval('[', 0, 1, ']')),
      RealKey("new_node_dissimilarity", &O::new_node_dissimilarity, Above(0)),
  }};
  return table;
}

void MapUpdateOptions::Validate() const {
  Table().Validate(*this);
}

Fingerprint UpdateFingerprint(const Fingerprint& map_fp, const Fingerprint& observed,
                              const MatchResult& match, const MapUpdateOptions& o,
                              FingerprintUpdateStats* stats) {
  FingerprintUpdateStats st;
  Fingerprint out = map_fp;
  out.features.clear();
  const auto turned = [&](const Feature& q) { return WrapBearing(q.bearing + match.heading); };
  const auto unseen = [&](Feature f) {
    ++st.unseen;
    f.u = std::max(0.0, f.u - o.unseen_u_decrease);
    if (f.u < o.min_u) {
      ++st.deleted;
    } else {
      out.features.push_back(f);
    }
  };
  const auto added = [&](Feature q) {
    ++st.added;
    q.bearing = turned(q);
    out.features.push_back(q);
  };
  for (const AlignedPair& p : match.path) {
    if (p.reference >= 0 && p.query >= 0) {
      const Feature& r = map_fp.features.at(static_cast<std::size_t>(p.reference));
      const Feature& q = observed.features.at(static_cast<std::size_t>(p.query));
      if (r.symbol == q.symbol) {
        ++st.reobserved;
        Feature f = r;
        f.u = 0.5 * (r.u + q.u);
        f.value = 0.5 * (r.value + q.value);
        const double b = turned(q);
        f.bearing = WrapBearing(
            std::atan2(std::sin(r.bearing) + std::sin(b), std::cos(r.bearing) + std::cos(b)));
        out.features.push_back(f);
      } else {
        unseen(r);
        added(q);
      }
    } else if (p.reference >= 0) {
      unseen(map_fp.features.at(static_cast<std::size_t>(p.reference)));
    } else if (p.query >= 0) {
      added(observed.features.at(static_cast<std::size_t>(p.query)));
    }
  }
  std::stable_sort(out.features.begin(), out.features.end(),
                   [](const Feature& a, const Feature& b) { return a.bearing < b.bearing; });
  if (stats) *stats = st;
  return out;
}

}  // namespace fp
