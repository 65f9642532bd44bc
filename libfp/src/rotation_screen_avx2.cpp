// The AVX2 instantiation of the screening kernel (rotation_screen_kernel.inc): 16 uint16 lanes
// in one 256-bit register (vpsubusw / vpminuw). This TU alone is compiled with -mavx2 and holds
// no code that other TUs could share (everything is in an anonymous namespace), so no AVX2
// instruction can leak into the paths that run on CPUs without it; all_rotation_alignment.cpp
// calls it only when __builtin_cpu_supports("avx2").
#include <cstdint>

#include "rotation_screen_kernel.h"

#if defined(__AVX2__)
#include <immintrin.h>

namespace fp {
namespace detail {
namespace {

struct Ops {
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
};

#include "rotation_screen_kernel.inc"

}  // namespace

bool ScreenRotationsAvx2(const ScreenInput& in, std::uint16_t* scratch, int* out) {
  return ScreenImpl(in, scratch, out);
}

void QuantiseAvx2(const QuantiseInput& in, std::uint16_t* cost) {
  QuantiseImpl(in, cost);
}

}  // namespace detail
}  // namespace fp

#else  // a compiler or target without AVX2: the dispatcher never selects this path

namespace fp {
namespace detail {

bool ScreenRotationsAvx2(const ScreenInput& in, std::uint16_t* scratch, int* out) {
  return ScreenRotationsPortable(in, scratch, out);
}

void QuantiseAvx2(const QuantiseInput& in, std::uint16_t* cost) {
  QuantisePortable(in, cost);
}

}  // namespace detail
}  // namespace fp

#endif
