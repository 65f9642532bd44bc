// Private to libfp: the body of the int16 screening kernel (see rotation_screen_kernel.h),
// included inside an anonymous namespace by each instantiating TU after it defines `Ops`, so
// every instantiation has internal linkage (no ODR clash between the AVX2 and portable code).
//
// Ops provides: V, Load(const int16_t*), Store(int16_t*, V), Set1(int), Adds(V, V),
// Min(V, V), and Lanes(V, int16_t out[16]).

inline int SatAdd(int a, int b) {
  const int s = a + b;
  return s < fp::detail::kScreenSaturated ? s : fp::detail::kScreenSaturated;
}

// Rows i .. i+R-1 (0-based reference features) of one vector group whose first rotation's
// column offset is k0. H holds the DP row above the strip on entry and its last row on exit.
template <int R>
inline typename Ops::V Strip(const fp::detail::ScreenInput& in, int i, int k0, std::int16_t* H,
                             int* col0) {
  using V = typename Ops::V;
  constexpr int L = fp::detail::kScreenLanes;
  const int n = in.n;
  const std::int16_t* gq = in.gap_q + k0;
  const std::int16_t* s[R];
  V gr[R];
  V l[R];
  int c = *col0;
  for (int r = 0; r < R; ++r) {
    s[r] = in.sub + static_cast<long>(i + r) * in.width + k0;
    gr[r] = Ops::Set1(in.gap_r[i + r]);
    c = SatAdd(c, in.gap_r[i + r]);
    l[r] = Ops::Set1(c);  // V(i+r+1, 0): skipping the first i+r+1 reference features
  }
  V d0 = Ops::Load(H);
  V rowmin = l[R - 1];
  for (int j = 1; j <= n; ++j) {
    const V g = Ops::Load(gq + j - 1);
    const V up = Ops::Load(H + j * L);
    V cur = Ops::Min(Ops::Min(Ops::Adds(d0, Ops::Load(s[0] + j - 1)), Ops::Adds(up, gr[0])),
                     Ops::Adds(l[0], g));
    V diag = l[0];
    l[0] = cur;
    for (int r = 1; r < R; ++r) {
      const V v = Ops::Min(Ops::Min(Ops::Adds(diag, Ops::Load(s[r] + j - 1)), Ops::Adds(cur, gr[r])),
                           Ops::Adds(l[r], g));
      diag = l[r];
      l[r] = v;
      cur = v;
    }
    d0 = up;
    Ops::Store(H + j * L, cur);
    rowmin = Ops::Min(rowmin, cur);
  }
  Ops::Store(H, Ops::Set1(c));
  *col0 = c;
  return rowmin;
}

inline bool ScreenImpl(const fp::detail::ScreenInput& in, std::int16_t* H, int* out) {
  using V = typename Ops::V;
  constexpr int L = fp::detail::kScreenLanes;
  const int m = in.m;
  const int n = in.n;
  const int groups = (n + L - 1) / L;
  const bool may_abandon = in.abandon_above < fp::detail::kScreenSaturated;
  bool any_kept = false;
  std::int16_t lanes[L];
  for (int grp = 0; grp < groups; ++grp) {
    const int k0 = grp * L;
    // Row 0: V(0, j) skips the first j query features of the rotation.
    V acc = Ops::Set1(0);
    Ops::Store(H, acc);
    for (int j = 1; j <= n; ++j) {
      acc = Ops::Adds(acc, Ops::Load(in.gap_q + k0 + j - 1));
      Ops::Store(H + j * L, acc);
    }
    int col0 = 0;
    bool abandoned = false;
    V rowmin = acc;
    for (int i = 0; i < m;) {
      switch (m - i) {
        case 1: rowmin = Strip<1>(in, i, k0, H, &col0); i += 1; break;
        case 2: rowmin = Strip<2>(in, i, k0, H, &col0); i += 2; break;
        case 3: rowmin = Strip<3>(in, i, k0, H, &col0); i += 3; break;
        default: rowmin = Strip<4>(in, i, k0, H, &col0); i += 4; break;
      }
      if (may_abandon && i < m) {
        // Every path crosses this row and costs are >= 0, so the row's minimum (per lane) is
        // a lower bound of that rotation's final value.
        Ops::Lanes(rowmin, lanes);
        int lowest = fp::detail::kScreenSaturated;
        for (int t = 0; t < L; ++t) lowest = lanes[t] < lowest ? lanes[t] : lowest;
        if (lowest > in.abandon_above) {
          abandoned = true;
          break;
        }
      }
    }
    if (!abandoned) {
      Ops::Lanes(Ops::Load(H + n * L), lanes);
      for (int t = 0; t < L; ++t) any_kept |= lanes[t] <= in.abandon_above;
    }
    for (int t = 0; t < L && k0 + t < n; ++t) out[k0 + t] = lanes[t];
  }
  return any_kept;
}
