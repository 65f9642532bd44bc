// The portable instantiation of the screening kernel (rotation_screen_kernel.inc): 16 int16
// lanes as a plain array, which compilers turn into baseline SIMD (SSE2 on x86-64) or scalar
// code. It computes exactly the integers of the AVX2 instantiation; it is the fallback on CPUs
// without AVX2 and the path tests force to check that.
#include <cstdint>

#include "rotation_screen_kernel.h"

namespace fp {
namespace detail {
namespace {

struct Ops {
  struct V {
    std::int16_t x[kScreenLanes];
  };
  static V Load(const std::int16_t* p) {
    V v;
    for (int t = 0; t < kScreenLanes; ++t) v.x[t] = p[t];
    return v;
  }
  static void Store(std::int16_t* p, const V& v) {
    for (int t = 0; t < kScreenLanes; ++t) p[t] = v.x[t];
  }
  static V Set1(int a) {
    V v;
    for (int t = 0; t < kScreenLanes; ++t) v.x[t] = static_cast<std::int16_t>(a);
    return v;
  }
  static V Adds(const V& a, const V& b) {
    V v;
    for (int t = 0; t < kScreenLanes; ++t) {
      const int s = a.x[t] + b.x[t];  // operands are in [0, 32767]
      v.x[t] = static_cast<std::int16_t>(s < kScreenSaturated ? s : kScreenSaturated);
    }
    return v;
  }
  static V Min(const V& a, const V& b) {
    V v;
    for (int t = 0; t < kScreenLanes; ++t) v.x[t] = a.x[t] < b.x[t] ? a.x[t] : b.x[t];
    return v;
  }
  static void Lanes(const V& v, std::int16_t* out) { Store(out, v); }
};

#include "rotation_screen_kernel.inc"

}  // namespace

bool ScreenRotationsPortable(const ScreenInput& in, std::int16_t* scratch, int* out) {
  return ScreenImpl(in, scratch, out);
}

}  // namespace detail
}  // namespace fp
