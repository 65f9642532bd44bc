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

int WindowScreenAvx2(const WindowInput& in, std::uint16_t* scratch) {
  return WindowImpl(in, scratch);
}

namespace {

// Rows i .. i+R-1 of the exact DP, four rotations in the lanes; as ExactStrip in
// all_rotation_alignment.cpp, with the same operations in each lane.
template <int R>
inline void ExactStrip4(const ExactInput& in, int k, int i, double* row, double* left_edge) {
  const int n = in.n;
  const double* sr[R];
  __m256d gr[R], l[R];
  double edge = *left_edge;
  for (int s = 0; s < R; ++s) {
    sr[s] = in.sub + static_cast<long>(i + s) * 2 * n + k;
    gr[s] = _mm256_set1_pd(in.gap_r[i + s]);
    edge += in.gap_r[i + s];
    l[s] = _mm256_set1_pd(edge);
  }
  const double* gq = in.gap_q + k;
  __m256d d0 = _mm256_loadu_pd(row);
  for (int j = 1; j <= n; ++j) {
    const __m256d g = _mm256_loadu_pd(gq + j - 1);
    const __m256d up = _mm256_loadu_pd(row + 4 * j);
    __m256d cur = _mm256_min_pd(
        _mm256_min_pd(_mm256_add_pd(d0, _mm256_loadu_pd(sr[0] + j - 1)), _mm256_add_pd(up, gr[0])),
        _mm256_add_pd(l[0], g));
    __m256d diag = l[0];
    l[0] = cur;
    for (int s = 1; s < R; ++s) {
      const __m256d v =
          _mm256_min_pd(_mm256_min_pd(_mm256_add_pd(diag, _mm256_loadu_pd(sr[s] + j - 1)),
                                      _mm256_add_pd(cur, gr[s])),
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
