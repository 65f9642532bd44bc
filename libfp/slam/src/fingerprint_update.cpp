#include "fp/slam/fingerprint_update.h"

#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cmath>

#include "fp/common/error.h"
#include "fp/common/ini_value.h"

namespace fp {

void MapUpdateOptions::Validate() const {
  if (!(unseen_u_decrease >= 0.0 && unseen_u_decrease <= 1.0)) {
    throw Error("[mapping] unseen_u_decrease=" + std::to_string(unseen_u_decrease) +
                ": must be in [0, 1]");
  }
  if (!(min_u >= 0.0 && min_u <= 1.0)) {
    throw Error("[mapping] min_u=" + std::to_string(min_u) + ": must be in [0, 1]");
  }
  if (!(new_node_dissimilarity > 0.0)) {
    throw Error("[mapping] new_node_dissimilarity=" + std::to_string(new_node_dissimilarity) +
                ": must be > 0");
  }
}

void MapUpdateOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c,
                                          const std::string& s) {
  unseen_u_decrease = c.read_double(s, "unseen_u_decrease", unseen_u_decrease);
  min_u = c.read_double(s, "min_u", min_u);
  new_node_dissimilarity = c.read_double(s, "new_node_dissimilarity", new_node_dissimilarity);
  Validate();
}

void MapUpdateOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c,
                                        const std::string& s) const {
  WriteExactDouble(c, s, "unseen_u_decrease", unseen_u_decrease);
  WriteExactDouble(c, s, "min_u", min_u);
  WriteExactDouble(c, s, "new_node_dissimilarity", new_node_dissimilarity);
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
