// Private to libfp: the body of the windowed screening kernel (windowed_rotation_bound.h),
// included inside an anonymous namespace by the AVX2 and portable TUs after they define a
// 16-lane `Ops` (see rotation_screen_kernel.inc for what Ops provides).
static_assert(Ops::kLanes == fp::detail::kWindowLanes, "the windowed kernel has 16 lanes");

// The windowed DP: as Strip, but lane l reads column offset[j] of its row table (the phase
// layout of windowed_rotation_bound.cpp makes the 16 lanes contiguous).
template <int R>
inline void WindowStrip(const fp::detail::WindowInput& in, int i, std::uint16_t* H) {
  using V = typename Ops::V;
  constexpr int L = fp::detail::kWindowLanes;
  const std::uint16_t* c[R];
  V l[R];
  const V top = Ops::Set1(fp::detail::kScreenTop);
  for (int r = 0; r < R; ++r) {
    c[r] = in.rows + static_cast<long>(in.row_index[i + r]) * in.row_stride;
    l[r] = top;
  }
  V d0 = top;
  for (int j = 1; j <= in.columns; ++j) {
    const int o = in.offset[j];
    const V up = Ops::Load(H + j * L);
    V cur = Ops::Min(Ops::Min(Ops::SubSat(d0, Ops::Load(c[0] + o)), up), l[0]);
    V diag = l[0];
    l[0] = cur;
    for (int r = 1; r < R; ++r) {
      const V v = Ops::Min(Ops::Min(Ops::SubSat(diag, Ops::Load(c[r] + o)), cur), l[r]);
      diag = l[r];
      l[r] = v;
      cur = v;
    }
    d0 = up;
    Ops::Store(H + j * L, cur);
  }
}

inline int WindowImpl(const fp::detail::WindowInput& in, std::uint16_t* H) {
  constexpr int L = fp::detail::kWindowLanes;
  for (int j = 0; j <= in.columns; ++j) {
    for (int t = 0; t < L; ++t) H[j * L + t] = fp::detail::kScreenTop;
  }
  for (int i = 0; i < in.m;) {
    switch (in.m - i) {
      case 1:
        WindowStrip<1>(in, i, H);
        i += 1;
        break;
      case 2:
        WindowStrip<2>(in, i, H);
        i += 2;
        break;
      case 3:
        WindowStrip<3>(in, i, H);
        i += 3;
        break;
      default:
        WindowStrip<4>(in, i, H);
        i += 4;
        break;
    }
  }
  std::uint16_t lanes[L];
  Ops::Store(lanes, Ops::Load(H + in.columns * L));
  int lowest = fp::detail::kScreenTop;
  for (int t = 0; t < L; ++t) lowest = lanes[t] < lowest ? lanes[t] : lowest;
  return lowest - fp::detail::kScreenTop;
}
