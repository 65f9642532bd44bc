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
  // compiler's own vectorisation of that loop emulates the unsigned conversion with blends.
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

// Four doubles per vector for the exact passes (exact_pass_kernel.inc).
struct DOps {
  static constexpr int kLanes = 4;
  using V = __m256d;
  static V Load(const double* p) { return _mm256_loadu_pd(p); }
  static void Store(double* p, V v) { _mm256_storeu_pd(p, v); }
  static V Set1(double a) { return _mm256_set1_pd(a); }
  static V Add(V a, V b) { return _mm256_add_pd(a, b); }
  static V Mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V Min(V a, V b) { return _mm256_min_pd(b, a); }  // std::min(a, b)
};

#include "exact_pass_kernel.inc"

}  // namespace

void ExactRotations4Avx2(const ExactInput& in, int k, double* row, double* out) {
  ExactVectorPass(in, k, row, out);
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
