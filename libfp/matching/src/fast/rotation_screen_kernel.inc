// Private to libfp: the body of the screening kernel (see rotation_screen_kernel.h), included
// inside an anonymous namespace by each instantiating TU after it defines `Ops`, so every
// instantiation has internal linkage (no ODR clash between the AVX-512, AVX2 and portable
// code).
//
// Ops provides: kLanes (uint16 lanes per vector, the rotations of one group), V,
// Load(const uint16_t*), Store(uint16_t*, V), Set1(int), SubSat(V, V), AddSat(V, V), Min(V, V)
// (all unsigned 16-bit), and QuantiseHead (see QuantiseRow).

// One row of the integer costs (QuantiseInput): Ops::QuantiseHead does the first entries
// with explicit vector code (it returns how many), this loop the rest, with the same
// operations in the same order so that both give the same integers. s' >= 0 gives x <= 1/2,
// which floors to 0.
inline void QuantiseRow(const double* __restrict half, const double* __restrict term, double ua,
                        double gr, double inv, int n, std::uint16_t* __restrict out) {
  for (int t = Ops::QuantiseHead(half, term, ua, gr, inv, n, out); t < n; ++t) {
    double x = (gr + term[t] - half[t] * ua) * inv + 0.5;
    x = x > 0.0 ? x : 0.0;
    x = x < 65535.0 ? x : 65535.0;
    out[t] = static_cast<std::uint16_t>(static_cast<int>(x));
  }
}

// Copies the first n entries cyclically up to `width` (any width >= n).
inline void Cycle(std::uint16_t* row, int n, int width) {
  for (int at = n; at < width; at += n) {
    std::memcpy(row + at, row, sizeof(std::uint16_t) * (width - at < n ? width - at : n));
  }
}

inline void QuantiseRows(const fp::detail::QuantiseInput& in, std::uint16_t* cost, int begin,
                         int end) {
  const int n = in.n;
  const int w = in.width;
  for (int i = begin; i < end; ++i) {
    const double* half = in.half + static_cast<long>(in.symbol[i]) * 2 * n;
    const double* term = in.query_term + static_cast<long>(in.symbol[i]) * n;
    std::uint16_t* out = cost + static_cast<long>(i) * w;
    const double gap = in.occlusion * in.u_r[i];  // the reference's skip of row i
    QuantiseRow(half, term, in.u_r[i], gap, in.inv, n, out);
    Cycle(out, n, w);  // cyclic columns
  }
}

// One column j of a strip of R rows: prev holds the strip's values at column j − 1, next
// receives those at column j, diag the row above the strip at column j − 1 on entry and at
// column j on exit (it is the diagonal neighbour of the next column's first row).
template <int R>
inline void StripColumn(const std::uint16_t* const (&c)[R], int j, std::uint16_t* H,
                        const typename Ops::V (&prev)[R], typename Ops::V (&next)[R],
                        typename Ops::V& diag) {
  constexpr int L = Ops::kLanes;
  const typename Ops::V up = Ops::Load(H + j * L);
  typename Ops::V cur = Ops::Min(Ops::Min(Ops::SubSat(diag, Ops::Load(c[0] + j - 1)), up), prev[0]);
  next[0] = cur;
  for (int r = 1; r < R; ++r) {
    cur = Ops::Min(Ops::Min(Ops::SubSat(prev[r - 1], Ops::Load(c[r] + j - 1)), cur), prev[r]);
    next[r] = cur;
  }
  Ops::Store(H + j * L, cur);
  diag = up;
}

// Rows i .. i+R-1 (0-based) of one vector group whose first rotation is k0. H holds the DP row
// above the strip on entry and the strip's last row on exit. Two columns per iteration, the
// roles of the two value arrays swapped between them, so that no register is copied to carry
// a column's values into the next (register copies would be a third of the loop's instructions).
template <int R>
inline void Strip(const fp::detail::ScreenInput& in, int i, int k0, std::uint16_t* H) {
  using V = typename Ops::V;
  const int n = in.n;
  const std::uint16_t* c[R];
  V a[R], b[R];
  const V top = Ops::Set1(fp::detail::kScreenTop);
  for (int r = 0; r < R; ++r) {
    c[r] = in.cost + static_cast<long>(i + r) * in.width + k0;
    b[r] = top;  // column 0 of the shifted DP
  }
  V diag = top;
  int j = 1;
  for (; j < n; j += 2) {
    StripColumn<R>(c, j, H, b, a, diag);
    StripColumn<R>(c, j + 1, H, a, b, diag);
  }
  if (j == n) StripColumn<R>(c, j, H, b, a, diag);
}

// After row `row` (1-based): true when every lane is provably above the limit.
inline bool AllAbove(const fp::detail::ScreenInput& in, int row, const std::uint16_t* H,
                     const std::uint16_t* prefix, std::uint16_t* lanes) {
  using V = typename Ops::V;
  constexpr int L = Ops::kLanes;
  V low = Ops::Load(H);  // column 0: S = 65535, the prefix is 0
  for (int j = 1; j <= in.n; ++j) {
    low = Ops::Min(low, Ops::AddSat(Ops::Load(H + j * L), Ops::Load(prefix + j * L)));
  }
  Ops::Store(lanes, low);
  for (int t = 0; t < L; ++t) {
    if (lanes[t] <= in.abandon_above[row]) return false;
  }
  return true;
}

inline bool ScreenImpl(const fp::detail::ScreenInput& in, std::uint16_t* H, int* out) {
  constexpr int L = Ops::kLanes;
  const int m = in.m;
  const int n = in.n;
  const int groups = (n + L - 1) / L;
  const bool may_abandon = in.abandon_above != nullptr;
  std::uint16_t* prefix = H + (n + 1) * L;  // per lane: gap_prefix[k + j] − gap_prefix[k]
  bool any_kept = false;
  std::uint16_t lanes[L];
  int rows_ready = in.quantise != nullptr ? 0 : m;
  if (!may_abandon && rows_ready < m) {  // nothing to save by waiting: one pass over the rows
    QuantiseRows(*in.quantise, in.cost, 0, m);
    rows_ready = m;
  }
  for (int grp = 0; grp < groups; ++grp) {
    const int k0 = grp * L;
    for (int j = 0; j <= n; ++j) {
      for (int t = 0; t < L; ++t) H[j * L + t] = fp::detail::kScreenTop;
    }
    if (may_abandon) {
      // Saturating at 65535 only lowers the bound: still a lower bound.
      for (int j = 0; j <= n; ++j) {
        for (int t = 0; t < L; ++t) {
          const std::int32_t d = in.gap_prefix[k0 + t + j] - in.gap_prefix[k0 + t];
          prefix[j * L + t] = static_cast<std::uint16_t>(d < 65535 ? d : 65535);
        }
      }
    }
    bool abandoned = false;
    for (int i = 0; i < m;) {
      const int strip_end = i + (m - i < 4 ? m - i : 4);
      if (strip_end > rows_ready) {
        QuantiseRows(*in.quantise, in.cost, rows_ready, strip_end);
        rows_ready = strip_end;
      }
      switch (m - i) {
        case 1:
          Strip<1>(in, i, k0, H);
          i += 1;
          break;
        case 2:
          Strip<2>(in, i, k0, H);
          i += 2;
          break;
        case 3:
          Strip<3>(in, i, k0, H);
          i += 3;
          break;
        default:
          Strip<4>(in, i, k0, H);
          i += 4;
          break;
      }
      // Every path to (m, n) crosses row i and costs are >= 0, so min_j V(i, j) bounds the
      // rotation's final cost from below.
      if (may_abandon && i < m && AllAbove(in, i, H, prefix, lanes)) {
        abandoned = true;
        break;
      }
    }
    Ops::Store(lanes, Ops::Load(H + n * L));
    for (int t = 0; t < L && k0 + t < n; ++t) {
      out[k0 + t] = abandoned ? fp::detail::kScreenAbandoned : lanes[t] - fp::detail::kScreenTop;
    }
    any_kept |= !abandoned;
  }
  return any_kept;
}
