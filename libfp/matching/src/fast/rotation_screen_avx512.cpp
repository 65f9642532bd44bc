// The AVX-512BW instantiation of the screening kernel (rotation_screen_kernel.inc): 32 uint16
// lanes in one 512-bit register, and the exact re-scoring of eight rotations per pass in
// 512-bit doubles. On CPUs whose vector units are 512 bits wide this halves the screening's
// instruction count against AVX2 at the same throughput per instruction. This TU alone is
// compiled with -mavx512f -mavx512bw and holds no code that other TUs could share (everything
// is in an anonymous namespace but the entry points), so no AVX-512 instruction can leak into
// the paths that run on CPUs without it; all_rotation_alignment.cpp calls it only when
// __builtin_cpu_supports("avx512bw").
#include <cstdint>
#include <cstring>

#include "rotation_screen_kernel.h"

#if defined(__AVX512F__) && defined(__AVX512BW__)
// GCC 12's AVX-512 intrinsics pass a deliberately uninitialised "merge source" to the builtins,
// which -Wmaybe-uninitialized reports once inlined (GCC bug 105593); nothing here reads it.
// (clang has no such warning group and would warn about the pragma.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

namespace fp {
namespace detail {
namespace {

struct Ops {
  static constexpr int kLanes = 32;
  using V = __m512i;
  static V Load(const std::uint16_t* p) { return _mm512_loadu_si512(p); }
  static void Store(std::uint16_t* p, V v) { _mm512_storeu_si512(p, v); }
  static V Set1(int a) { return _mm512_set1_epi16(static_cast<short>(a)); }
  static V SubSat(V a, V b) { return _mm512_subs_epu16(a, b); }
  static V AddSat(V a, V b) { return _mm512_adds_epu16(a, b); }
  static V Min(V a, V b) { return _mm512_min_epu16(a, b); }
  // 16 entries per step: QuantiseRow's operations on eight doubles at a time, truncated to
  // int32 and narrowed to uint16 (exact: the values are already clamped to [0, 65535]).
  static int QuantiseHead(const double* half, const double* term, double ua, double gr, double inv,
                          int n, std::uint16_t* out) {
    const __m512d vua = _mm512_set1_pd(ua), vgr = _mm512_set1_pd(gr), vinv = _mm512_set1_pd(inv);
    const __m512d half_step = _mm512_set1_pd(0.5), zero = _mm512_setzero_pd();
    const __m512d top = _mm512_set1_pd(65535.0);
    const auto eight = [&](int t) {
      __m512d x = _mm512_sub_pd(_mm512_add_pd(vgr, _mm512_loadu_pd(term + t)),
                                _mm512_mul_pd(_mm512_loadu_pd(half + t), vua));
      x = _mm512_add_pd(_mm512_mul_pd(x, vinv), half_step);
      x = _mm512_min_pd(_mm512_max_pd(x, zero), top);
      return _mm512_cvttpd_epi32(x);
    };
    int t = 0;
    for (; t + 16 <= n; t += 16) {
      const __m512i both = _mm512_inserti64x4(_mm512_castsi256_si512(eight(t)), eight(t + 8), 1);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + t), _mm512_cvtepi32_epi16(both));
    }
    return t;
  }
};

#include "rotation_screen_kernel.inc"

// Eight doubles per vector for the exact passes (exact_pass_kernel.inc).
struct DOps {
  static constexpr int kLanes = 8;
  using V = __m512d;
  static V Load(const double* p) { return _mm512_loadu_pd(p); }
  static void Store(double* p, V v) { _mm512_storeu_pd(p, v); }
  static V Set1(double a) { return _mm512_set1_pd(a); }
  static V Add(V a, V b) { return _mm512_add_pd(a, b); }
  static V Mul(V a, V b) { return _mm512_mul_pd(a, b); }
  static V Min(V a, V b) { return _mm512_min_pd(b, a); }  // std::min(a, b)
};

#include "exact_pass_kernel.inc"

// One column of the paired windowed DP (as StripColumn in rotation_screen_kernel.inc, the two
// references' row tables side by side in one vector).
template <int R>
inline void WindowPairColumn(const std::uint16_t* const (&a)[R], const std::uint16_t* const (&b)[R],
                             int o, std::uint16_t* h, const Ops::V (&prev)[R], Ops::V (&next)[R],
                             Ops::V& diag) {
  const auto costs = [o](const std::uint16_t* pa, const std::uint16_t* pb) {
    return _mm512_inserti64x4(
        _mm512_castsi256_si512(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(pa + o))),
        _mm256_loadu_si256(reinterpret_cast<const __m256i*>(pb + o)), 1);
  };
  const Ops::V up = Ops::Load(h);
  Ops::V cur = Ops::Min(Ops::Min(Ops::SubSat(diag, costs(a[0], b[0])), up), prev[0]);
  next[0] = cur;
  for (int r = 1; r < R; ++r) {
    cur = Ops::Min(Ops::Min(Ops::SubSat(prev[r - 1], costs(a[r], b[r])), cur), prev[r]);
    next[r] = cur;
  }
  Ops::Store(h, cur);
  diag = up;
}

// Rows i .. i+R-1 of the paired windowed DP, two columns per iteration (no register copies).
template <int R>
inline void WindowPairStrip(const WindowPairInput& in, int i, std::uint16_t* H) {
  constexpr int L = Ops::kLanes;
  const std::uint16_t* a[R];
  const std::uint16_t* b[R];
  Ops::V x[R], y[R];
  const Ops::V top = Ops::Set1(kScreenTop);
  for (int r = 0; r < R; ++r) {
    const int ra = i + r < in.m_a ? in.row_index_a[i + r] : in.zero_row;
    const int rb = i + r < in.m_b ? in.row_index_b[i + r] : in.zero_row;
    a[r] = in.rows + static_cast<long>(ra) * in.row_stride;
    b[r] = in.rows + static_cast<long>(rb) * in.row_stride;
    y[r] = top;
  }
  Ops::V diag = top;
  int j = 1;
  for (; j < in.columns; j += 2) {
    WindowPairColumn<R>(a, b, in.offset[j], H + j * L, y, x, diag);
    WindowPairColumn<R>(a, b, in.offset[j + 1], H + (j + 1) * L, x, y, diag);
  }
  if (j == in.columns) WindowPairColumn<R>(a, b, in.offset[j], H + j * L, y, x, diag);
}

}  // namespace

void WindowScreenPairAvx512(const WindowPairInput& in, std::uint16_t* H, int* lowest_a,
                            int* lowest_b) {
  constexpr int L = Ops::kLanes;
  const Ops::V top = Ops::Set1(kScreenTop);
  for (int j = 0; j <= in.columns; ++j) Ops::Store(H + j * L, top);
  const int m = in.m_a > in.m_b ? in.m_a : in.m_b;
  for (int i = 0; i < m;) {
    switch (m - i) {
      case 1:
        WindowPairStrip<1>(in, i, H);
        i += 1;
        break;
      case 2:
        WindowPairStrip<2>(in, i, H);
        i += 2;
        break;
      case 3:
        WindowPairStrip<3>(in, i, H);
        i += 3;
        break;
      default:
        WindowPairStrip<4>(in, i, H);
        i += 4;
        break;
    }
  }
  const __m512i last = Ops::Load(H + in.columns * L);
  // The smallest of each half: unsigned 16-bit minima over lanes 0–15 and 16–31.
  alignas(64) std::uint16_t lanes[L];
  Ops::Store(lanes, last);
  int low_a = kScreenTop, low_b = kScreenTop;
  for (int t = 0; t < L / 2; ++t) {
    low_a = lanes[t] < low_a ? lanes[t] : low_a;
    low_b = lanes[L / 2 + t] < low_b ? lanes[L / 2 + t] : low_b;
  }
  *lowest_a = low_a - kScreenTop;
  *lowest_b = low_b - kScreenTop;
}

bool ScreenRotationsAvx512(const ScreenInput& in, std::uint16_t* scratch, int* out) {
  return ScreenImpl(in, scratch, out);
}

void ExactRotations8Avx512(const ExactInput& in, int k, double* row, double* out) {
  ExactVectorPass(in, k, row, out);
}

}  // namespace detail
}  // namespace fp

#else  // a compiler or target without AVX-512BW: the dispatcher never selects this path

namespace fp {
namespace detail {

bool ScreenRotationsAvx512(const ScreenInput& in, std::uint16_t* scratch, int* out) {
  return ScreenRotationsPortable(in, scratch, out);
}

void ExactRotations8Avx512(const ExactInput&, int, double*, double*) {}  // never selected

void WindowScreenPairAvx512(const WindowPairInput&, std::uint16_t*, int*, int*) {}  // never

}  // namespace detail
}  // namespace fp

#endif
