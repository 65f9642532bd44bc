// The AVX2 instantiation of the screening kernel (rotation_screen_kernel.inc): 16 uint16 lanes
// in one 256-bit register (vpsubusw / vpminuw). This TU alone is compiled with -mavx2 and holds
// no code that other TUs could share (everything is in an anonymous namespace), so no AVX2
// instruction can leak into the paths that run on CPUs without it; all_rotation_alignment.cpp
// calls it only when __builtin_cpu_supports("avx2").
#include <cstdint>
#include <cstring>

#include "rotation_screen_kernel.h"

#if defined(__AVX2__)
#include <immintrin.h>

namespace fp {
namespace detail {
namespace {

struct Ops {
  static constexpr int kLanes = 16;
  using V = __m256i;
  static V Load(const std::uint16_t* p) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
  }
  static void Store(std::uint16_t* p, V v) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v);
  }
  static V Set1(int a) { return _mm256_set1_epi16(static_cast<short>(a)); }
  static V SubSat(V a, V b) { return _mm256_subs_epu16(a, b); }
  static V AddSat(V a, V b) { return _mm256_adds_epu16(a, b); }
  static V Min(V a, V b) { return _mm256_min_epu16(a, b); }
  // 16 entries per step: QuantiseRow's operations on four doubles at a time, truncated to
  // int32 and packed to uint16 (exact: the values are already clamped to [0, 65535]). The
  // compiler's own vectorisation of that loop emulated the unsigned conversion with blends.
  static int QuantiseHead(const double* half, const double* term, double ua, double gr, double inv,
                          int n, std::uint16_t* out) {
    const __m256d vua = _mm256_set1_pd(ua), vgr = _mm256_set1_pd(gr), vinv = _mm256_set1_pd(inv);
    const __m256d half_step = _mm256_set1_pd(0.5), zero = _mm256_setzero_pd();
    const __m256d top = _mm256_set1_pd(65535.0);
    const auto four = [&](int t) {
      __m256d x = _mm256_sub_pd(_mm256_add_pd(vgr, _mm256_loadu_pd(term + t)),
                                _mm256_mul_pd(_mm256_loadu_pd(half + t), vua));
      x = _mm256_add_pd(_mm256_mul_pd(x, vinv), half_step);
      x = _mm256_min_pd(_mm256_max_pd(x, zero), top);
      return _mm256_cvttpd_epi32(x);
    };
    int t = 0;
    for (; t + 16 <= n; t += 16) {
      const __m256i lo = _mm256_set_m128i(four(t + 4), four(t));
      const __m256i hi = _mm256_set_m128i(four(t + 12), four(t + 8));
      // packus works per 128-bit half: [lo0 hi0 lo1 hi1] in 64-bit blocks; permute to order.
      const __m256i packed = _mm256_permute4x64_epi64(_mm256_packus_epi32(lo, hi), 0xD8);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + t), packed);
    }
    return t;
  }
};

#include "rotation_screen_kernel.inc"
#include "window_screen_kernel.inc"

}  // namespace

bool ScreenRotationsAvx2(const ScreenInput& in, std::uint16_t* scratch, int* out) {
  return ScreenImpl(in, scratch, out);
}

int WindowScreenAvx2(const WindowInput& in, std::uint16_t* scratch) {
  return WindowImpl(in, scratch);
}

namespace {

// Rows i .. i+R-1 of the exact DP, four rotations in the lanes; as ExactStrip in
// all_rotation_alignment.cpp, with the same operations in each lane (the substitution cost
// half·(u_a + u_b) formed in place, as the reference forms it).
template <int R>
inline void ExactStrip4(const ExactInput& in, int k, int i, double* row, double* left_edge) {
  const int n = in.n;
  const double* hr[R];
  __m256d gr[R], ur[R], l[R];
  double edge = *left_edge;
  for (int s = 0; s < R; ++s) {
    hr[s] = in.half + static_cast<long>(in.symbol[i + s]) * 2 * n + k;
    gr[s] = _mm256_set1_pd(in.gap_r[i + s]);
    ur[s] = _mm256_set1_pd(in.u_r[i + s]);
    edge += in.gap_r[i + s];
    l[s] = _mm256_set1_pd(edge);
  }
  const double* gq = in.gap_q + k;
  const double* uq = in.u_q + k;
  __m256d d0 = _mm256_loadu_pd(row);
  for (int j = 1; j <= n; ++j) {
    const __m256d g = _mm256_loadu_pd(gq + j - 1);
    const __m256d u = _mm256_loadu_pd(uq + j - 1);
    const __m256d up = _mm256_loadu_pd(row + 4 * j);
    const __m256d sub0 = _mm256_mul_pd(_mm256_loadu_pd(hr[0] + j - 1), _mm256_add_pd(ur[0], u));
    __m256d cur = _mm256_min_pd(_mm256_min_pd(_mm256_add_pd(d0, sub0), _mm256_add_pd(up, gr[0])),
                                _mm256_add_pd(l[0], g));
    __m256d diag = l[0];
    l[0] = cur;
    for (int s = 1; s < R; ++s) {
      const __m256d sub = _mm256_mul_pd(_mm256_loadu_pd(hr[s] + j - 1), _mm256_add_pd(ur[s], u));
      const __m256d v =
          _mm256_min_pd(_mm256_min_pd(_mm256_add_pd(diag, sub), _mm256_add_pd(cur, gr[s])),
                        _mm256_add_pd(l[s], g));
      diag = l[s];
      l[s] = v;
      cur = v;
    }
    d0 = up;
    _mm256_storeu_pd(row + 4 * j, cur);
  }
  _mm256_storeu_pd(row, _mm256_set1_pd(edge));
  *left_edge = edge;
}

}  // namespace

void ExactRotations4Avx2(const ExactInput& in, int k, double* row, double* out) {
  const int n = in.n;
  __m256d acc = _mm256_setzero_pd();
  _mm256_storeu_pd(row, acc);
  for (int j = 1; j <= n; ++j) {
    acc = _mm256_add_pd(acc, _mm256_loadu_pd(in.gap_q + k + j - 1));
    _mm256_storeu_pd(row + 4 * j, acc);
  }
  double edge = 0.0;
  for (int i = 0; i < in.m;) {
    switch (in.m - i) {
      case 1:
        ExactStrip4<1>(in, k, i, row, &edge);
        i += 1;
        break;
      case 2:
        ExactStrip4<2>(in, k, i, row, &edge);
        i += 2;
        break;
      case 3:
        ExactStrip4<3>(in, k, i, row, &edge);
        i += 3;
        break;
      default:
        ExactStrip4<4>(in, k, i, row, &edge);
        i += 4;
        break;
    }
  }
  _mm256_storeu_pd(out, _mm256_loadu_pd(row + 4 * n));
}

}  // namespace detail
}  // namespace fp

#else  // a compiler or target without AVX2: the dispatcher never selects this path

namespace fp {
namespace detail {

bool ScreenRotationsAvx2(const ScreenInput& in, std::uint16_t* scratch, int* out) {
  return ScreenRotationsPortable(in, scratch, out);
}

int WindowScreenAvx2(const WindowInput& in, std::uint16_t* scratch) {
  return WindowScreenPortable(in, scratch);
}

void ExactRotations4Avx2(const ExactInput&, int, double*, double*) {}  // never selected

}  // namespace detail
}  // namespace fp

#endif
