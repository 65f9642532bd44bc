// Private to libfp: the int16 screening kernel of the all-rotation alignment
// (all_rotation_alignment.h), written once over a 16-lane vector type `Ops` and instantiated
// twice: with AVX2 intrinsics (rotation_screen_avx2.cpp, a TU compiled with -mavx2 that holds
// nothing else) and with plain arrays (rotation_screen_portable.cpp, baseline x86-64/any CPU).
// Both compute the same integers, so the dispatch cannot change a result.
//
// Lane l of vector group g is rotation k = 16·g + l of the query (lanes past the last rotation
// repeat rotations k − n: the tables are cyclic, so they are valid, merely redundant). The DP
// is Needleman–Wunsch at minimum cost with saturating int16 adds (saturation is min(·, 32767)
// and commutes with the DP's min/+ since all costs are >= 0). Rows are processed in strips of
// four so that four independent dependency chains keep the vector units busy and the row
// buffer is read and written once per strip instead of once per row.
#pragma once

#include <cstdint>

namespace fp {
namespace detail {

/// Saturation value of the screening DP: "at least this many steps".
inline constexpr int kScreenSaturated = 32767;
/// Lanes (rotations) per vector group.
inline constexpr int kScreenLanes = 16;

/// Inputs of one (reference, query) screening, quantised to integer steps by the caller.
struct ScreenInput {
  int m = 0;  ///< reference features (DP rows)
  int n = 0;  ///< query features (DP columns), >= 1
  /// Query columns, cyclic, `width` = n + 16·groups entries each: gap_q[t] = skip(Q_{t mod n}).
  const std::int16_t* gap_q = nullptr;
  /// gap_r[i] = skip(R_i), m entries.
  const std::int16_t* gap_r = nullptr;
  /// sub[i·width + t] = align(R_i, Q_{t mod n}).
  const std::int16_t* sub = nullptr;
  int width = 0;
  /// Early abandon: stop once every cell of some row is > abandon_above (never with 32767).
  int abandon_above = kScreenSaturated;
};

/// Writes out[k] for k in [0, n): the int16 DP value of rotation k (saturated at 32767), or
/// returns false (out unspecified) when it abandoned because every rotation exceeds
/// abandon_above. `scratch` holds (n + 1)·16 int16.
using ScreenFunction = bool (*)(const ScreenInput& in, std::int16_t* scratch, int* out);

bool ScreenRotationsPortable(const ScreenInput& in, std::int16_t* scratch, int* out);
bool ScreenRotationsAvx2(const ScreenInput& in, std::int16_t* scratch, int* out);

}  // namespace detail
}  // namespace fp
