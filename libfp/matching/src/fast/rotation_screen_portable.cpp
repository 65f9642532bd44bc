// The portable instantiation of the screening kernel (rotation_screen_kernel.inc): 16 uint16
// lanes as two SSE2 registers on x86-64 (SSE2 is part of the x86-64 baseline; SSE2 has no
// unsigned 16-bit min, so min(a, b) = a − sat(a − b)), or a plain array elsewhere. It computes
// exactly the integers of the AVX2 instantiation; it is the fallback on CPUs without AVX2 and
// the path tests force to check that.
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "rotation_screen_kernel.h"

namespace fp {
namespace detail {
namespace {

#if defined(__SSE2__)

struct Ops {
  static constexpr int kLanes = 16;
  struct V {
    __m128i lo, hi;
  };
  static V Load(const std::uint16_t* p) {
    return {_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)),
            _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 8))};
  }
  static void Store(std::uint16_t* p, const V& v) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), v.lo);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + 8), v.hi);
  }
  static V Set1(int a) {
    const __m128i x = _mm_set1_epi16(static_cast<short>(a));
    return {x, x};
  }
  static V SubSat(const V& a, const V& b) {
    return {_mm_subs_epu16(a.lo, b.lo), _mm_subs_epu16(a.hi, b.hi)};
  }
  static V AddSat(const V& a, const V& b) {
    return {_mm_adds_epu16(a.lo, b.lo), _mm_adds_epu16(a.hi, b.hi)};
  }
  static V Min(const V& a, const V& b) {
    return {_mm_sub_epi16(a.lo, _mm_subs_epu16(a.lo, b.lo)),
            _mm_sub_epi16(a.hi, _mm_subs_epu16(a.hi, b.hi))};
  }
  // QuantiseRow's plain loop does every entry (the compiler vectorises it as it can).
  static int QuantiseHead(const double*, const double*, double, double, double, int,
                          std::uint16_t*) {
    return 0;
  }
};

#else

struct Ops {
  static constexpr int kLanes = 16;
  struct V {
    std::uint16_t x[kLanes];
  };
  static V Load(const std::uint16_t* p) {
    V v;
    for (int t = 0; t < kLanes; ++t) v.x[t] = p[t];
    return v;
  }
  static void Store(std::uint16_t* p, const V& v) {
    for (int t = 0; t < kLanes; ++t) p[t] = v.x[t];
  }
  static V Set1(int a) {
    V v;
    for (int t = 0; t < kLanes; ++t) v.x[t] = static_cast<std::uint16_t>(a);
    return v;
  }
  static V SubSat(const V& a, const V& b) {
    V v;
    for (int t = 0; t < kLanes; ++t) {
      v.x[t] = static_cast<std::uint16_t>(a.x[t] > b.x[t] ? a.x[t] - b.x[t] : 0);
    }
    return v;
  }
  static V AddSat(const V& a, const V& b) {
    V v;
    for (int t = 0; t < kLanes; ++t) {
      const int s = a.x[t] + b.x[t];
      v.x[t] = static_cast<std::uint16_t>(s < 65535 ? s : 65535);
    }
    return v;
  }
  static V Min(const V& a, const V& b) {
    V v;
    for (int t = 0; t < kLanes; ++t) v.x[t] = a.x[t] < b.x[t] ? a.x[t] : b.x[t];
    return v;
  }
  // QuantiseRow's plain loop does every entry (the compiler vectorises it as it can).
  static int QuantiseHead(const double*, const double*, double, double, double, int,
                          std::uint16_t*) {
    return 0;
  }
};

#endif

#include "rotation_screen_kernel.inc"
#include "window_screen_kernel.inc"

}  // namespace

bool ScreenRotationsPortable(const ScreenInput& in, std::uint16_t* scratch, int* out) {
  return ScreenImpl(in, scratch, out);
}

int WindowScreenPortable(const WindowInput& in, std::uint16_t* scratch) {
  return WindowImpl(in, scratch);
}

}  // namespace detail
}  // namespace fp
