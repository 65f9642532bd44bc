// Private to libfp: the exact double DP of `DOps::kLanes` consecutive rotations, one per lane
// (rotation_screen_kernel.h ExactFunction), written once over a double vector type `DOps` and
// included inside an anonymous namespace by the AVX2 (4 lanes) and AVX-512 (8 lanes) TUs. Each
// lane performs the reference's operations (global_alignment.cpp RotationCost) in the
// reference's order: sub = half·(u_a + u_b) formed in place, then the sums diag + sub,
// up + gap_r, left + gap_q and their minimum (IEEE, no FMA: the TUs use -ffp-contract=off), so
// each lane holds the bits of GlobalAlignment for its rotation.
//
// DOps provides: kLanes, V, Load(const double*), Store(double*, V), Set1(double), Add(V, V),
// Mul(V, V), Min(V, V), where Min(a, b) must be std::min(a, b) per lane, ties and NaN included
// (b < a ? b : a, i.e. vminpd with the operands swapped: vminpd returns its second operand on
// ties), so that ±0 and NaN come out as the reference's std::min makes them.

// Rows i .. i+R-1 of the DP for the rotations k .. k + kLanes − 1 (ExactStrip in
// all_rotation_alignment.cpp is the scalar version).
template <int R>
inline void ExactVectorStrip(const fp::detail::ExactInput& in, int k, int i, double* row,
                             double* left_edge) {
  using V = typename DOps::V;
  constexpr int L = DOps::kLanes;
  const int n = in.n;
  const double* hr[R];
  V gr[R], ur[R], l[R];
  double edge = *left_edge;
  for (int s = 0; s < R; ++s) {
    hr[s] = in.half + static_cast<long>(in.symbol[i + s]) * 2 * n + k;
    const double gap = in.occlusion * in.u_r[i + s];  // the reference's skip of row i + s
    gr[s] = DOps::Set1(gap);
    ur[s] = DOps::Set1(in.u_r[i + s]);
    edge += gap;  // the reference's left_edge += gr, row after row
    l[s] = DOps::Set1(edge);
  }
  const double* gq = in.gap_q + k;
  const double* uq = in.u_q + k;
  V d0 = DOps::Load(row);
  for (int j = 1; j <= n; ++j) {
    const V g = DOps::Load(gq + j - 1);
    const V u = DOps::Load(uq + j - 1);
    const V up = DOps::Load(row + L * j);
    const V sub0 = DOps::Mul(DOps::Load(hr[0] + j - 1), DOps::Add(ur[0], u));
    V cur = DOps::Min(DOps::Min(DOps::Add(d0, sub0), DOps::Add(up, gr[0])), DOps::Add(l[0], g));
    V diag = l[0];
    l[0] = cur;
    for (int s = 1; s < R; ++s) {
      const V sub = DOps::Mul(DOps::Load(hr[s] + j - 1), DOps::Add(ur[s], u));
      const V v =
          DOps::Min(DOps::Min(DOps::Add(diag, sub), DOps::Add(cur, gr[s])), DOps::Add(l[s], g));
      diag = l[s];
      l[s] = v;
      cur = v;
    }
    d0 = up;
    DOps::Store(row + L * j, cur);
  }
  DOps::Store(row, DOps::Set1(edge));
  *left_edge = edge;
}

// out[l] = the cost of rotation k + l, l < kLanes, for 0 <= k <= n − kLanes; `row` holds
// (n + 1)·kLanes doubles.
inline void ExactVectorPass(const fp::detail::ExactInput& in, int k, double* row, double* out) {
  using V = typename DOps::V;
  constexpr int L = DOps::kLanes;
  V acc = DOps::Set1(0.0);
  DOps::Store(row, acc);
  for (int j = 1; j <= in.n; ++j) {
    acc = DOps::Add(acc, DOps::Load(in.gap_q + k + j - 1));  // the reference's top row
    DOps::Store(row + L * j, acc);
  }
  double edge = 0.0;
  for (int i = 0; i < in.m;) {
    switch (in.m - i) {
      case 1:
        ExactVectorStrip<1>(in, k, i, row, &edge);
        i += 1;
        break;
      case 2:
        ExactVectorStrip<2>(in, k, i, row, &edge);
        i += 2;
        break;
      case 3:
        ExactVectorStrip<3>(in, k, i, row, &edge);
        i += 3;
        break;
      default:
        ExactVectorStrip<4>(in, k, i, row, &edge);
        i += 4;
        break;
    }
  }
  DOps::Store(out, DOps::Load(row + L * in.n));
}
