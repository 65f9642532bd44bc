// The portable instantiation of the screening kernel (rotation_screen_kernel.inc): 16 uint16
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
    std::uint16_t x[kScreenLanes];
  };
  static V Load(const std::uint16_t* p) {
    V v;
    for (int t = 0; t < kScreenLanes; ++t) v.x[t] = p[t];
    return v;
  }
  static void Store(std::uint16_t* p, const V& v) {
    for (int t = 0; t < kScreenLanes; ++t) p[t] = v.x[t];
  }
  static V Set1(int a) {
    V v;
    for (int t = 0; t < kScreenLanes; ++t) v.x[t] = static_cast<std::uint16_t>(a);
    return v;
  }
  static V SubSat(const V& a, const V& b) {
    V v;
    for (int t = 0; t < kScreenLanes; ++t) {
      v.x[t] = static_cast<std::uint16_t>(a.x[t] > b.x[t] ? a.x[t] - b.x[t] : 0);
    }
    return v;
  }
  static V AddSat(const V& a, const V& b) {
    V v;
    for (int t = 0; t < kScreenLanes; ++t) {
      const int s = a.x[t] + b.x[t];
      v.x[t] = static_cast<std::uint16_t>(s < 65535 ? s : 65535);
    }
    return v;
  }
  static V Min(const V& a, const V& b) {
    V v;
    for (int t = 0; t < kScreenLanes; ++t) v.x[t] = a.x[t] < b.x[t] ? a.x[t] : b.x[t];
    return v;
  }
};

#include "rotation_screen_kernel.inc"

}  // namespace

bool ScreenRotationsPortable(const ScreenInput& in, std::uint16_t* scratch, int* out) {
  return ScreenImpl(in, scratch, out);
}

int WindowScreenPortable(const WindowInput& in, std::uint16_t* scratch) {
  return WindowImpl(in, scratch);
}

}  // namespace detail
}  // namespace fp
