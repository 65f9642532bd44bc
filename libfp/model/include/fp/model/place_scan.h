// The laser points a place was seen with: what a map node keeps besides its fingerprint, so
// that a later visit can be checked by aligning the two scans (fp/matching/scan_alignment.h).
// A fingerprint from one 180° laser says little about which of many look-alike corridor
// places it is; the geometry of the points says more.
#pragma once

#include <vector>

namespace fp {

/// One laser return in the robot frame (metres).
struct ScanPoint {
  double x = 0.0;
  double y = 0.0;
};

/// A place's merged laser scan, in the robot frame at the place.
using PlaceScan = std::vector<ScanPoint>;

}  // namespace fp
