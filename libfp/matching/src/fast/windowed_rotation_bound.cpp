#include "fp/matching/fast/windowed_rotation_bound.h"

#include <algorithm>
#include <cmath>

#include "rotation_screen_kernel.h"

namespace fp {

WindowedRotationBound::WindowedRotationBound(const CostModel& costs, bool with_uncertainty,
                                             bool avx2, int max_reference_size, double u_min,
                                             double u_max, bool avx512)
    : costs_(costs),
      with_uncertainty_(with_uncertainty),
      avx2_(avx2),
      avx512_(avx512),
      max_reference_size_(max_reference_size) {
  // Bands (low, high]; the outer ends cover every u of the map, even outside [0, 1].
  band_high_ = {0.6, 0.7, 0.8, 0.9, 0.99, std::max(1.0, u_max)};
  band_low_ = {std::min(0.0, u_min), 0.6, 0.7, 0.8, 0.9, 0.99};
}

std::vector<std::uint8_t> WindowedRotationBound::RowIndex(const PreparedReference& r) const {
  static_assert(kSymbolCount * kBands < 256, "a row index (and the zero row) fits a byte");
  std::vector<std::uint8_t> index(r.m);
  for (int i = 0; i < r.m; ++i) {
    int band = 0;
    while (band < kBands - 1 && r.u[i] > band_high_[band]) ++band;
    index[i] = static_cast<std::uint8_t>(r.symbol[i] * kBands + band);
  }
  return index;
}

WindowedQuery WindowedRotationBound::Prepare(const PreparedQuery& q) const {
  WindowedQuery w;
  w.n = q.n;
  if (q.n <= 1) return w;
  const int n = q.n;
  w.window = (n + detail::kWindowLanes - 1) / detail::kWindowLanes;
  w.columns = n + w.window - 1;
  w.gap_sum = q.gap_sum;
  const double occ = costs_.Occlusion();
  double max_gap = 0.0;
  for (int t = 0; t < n; ++t) max_gap = std::max(max_gap, q.gap[t]);
  // −V' <= Σ over diagonal moves of (occ·u_a + skip_b) <= occ·min(m, columns) + GQ + (W − 1)
  // times the largest query skip (a window's columns past n repeat query features).
  const int diagonals = std::min(max_reference_size_, w.columns);
  const double range = (occ * std::max(1.0, band_high_[kBands - 1]) * diagonals + q.gap_sum +
                        (w.window - 1) * max_gap) *
                       (1.0 + 1e-9);
  const double h = 0.5 * diagonals + 0.5;
  w.inv = range > 0.0 ? std::min((detail::kScreenTop - h - 4.0) / range, 1e200) : 1.0;
  // Phase layout: P_φ[t] = row[(φ + W·t) mod n]; DP column j reads P_φ[⌊(j−1)/W⌋ + lane] with
  // φ = (j − 1) mod W, so the 16 lanes (rotation windows W·lane) load contiguous memory.
  const int phase_length = (w.columns + w.window - 1) / w.window + detail::kWindowLanes + 1;
  w.row_stride = w.window * phase_length;
  w.offset.assign(w.columns + 1, 0);
  for (int j = 1; j <= w.columns; ++j) {
    w.offset[j] = ((j - 1) % w.window) * phase_length + (j - 1) / w.window;
  }
  w.rows.assign(static_cast<std::size_t>(kSymbolCount * kBands + 1) * w.row_stride, 0);
  std::vector<std::uint16_t> column(n);
  for (int s = 0; s < kSymbolCount; ++s) {
    for (int b = 0; b < kBands; ++b) {
      for (int t = 0; t < n; ++t) {
        const double half = q.HalfRow(s)[t];
        const double slope = half - occ;  // d s' / d u_a
        const double ua = with_uncertainty_ ? (slope <= 0.0 ? band_high_[b] : band_low_[b]) : 1.0;
        const double shifted = ua * slope + q.u[t] * half - q.gap[t];
        const double x = shifted < 0.0 ? std::min(-shifted * w.inv + 0.5, 65535.0) : 0.0;
        column[t] = static_cast<std::uint16_t>(static_cast<int>(x));
      }
      std::uint16_t* row = w.rows.data() + static_cast<std::size_t>(s * kBands + b) * w.row_stride;
      for (int phase = 0; phase < w.window; ++phase) {
        for (int t = 0; t < phase_length; ++t) {
          row[phase * phase_length + t] = column[(phase + static_cast<long>(w.window) * t) % n];
        }
      }
    }
  }
  return w;
}

bool WindowedRotationBound::Above(const PreparedReference& r,
                                  const std::vector<std::uint8_t>& row_index,
                                  const WindowedQuery& q, double limit) const {
  if (q.n <= 1 || r.m == 0 || r.m > max_reference_size_) return false;
  static thread_local std::vector<std::uint16_t> scratch;
  scratch.resize(static_cast<std::size_t>(q.columns + 1) * detail::kWindowLanes);
  detail::WindowInput in;
  in.m = r.m;
  in.columns = q.columns;
  in.rows = q.rows.data();
  in.row_stride = q.row_stride;
  in.row_index = row_index.data();
  in.offset = q.offset.data();
  const int lowest =
      (avx2_ ? detail::WindowScreenAvx2 : detail::WindowScreenPortable)(in, scratch.data());
  return Rejects(r, q, lowest, limit);
}

bool WindowedRotationBound::Rejects(const PreparedReference& r, const WindowedQuery& q, int lowest,
                                    double limit) {
  // cost·inv >= (GR + GQ)·inv + I − h, and the last 1/2 step covers the double arithmetic.
  const double h = 0.5 * std::min(r.m, q.columns) + 0.5;
  return (r.gap_sum + q.gap_sum) * q.inv + lowest - h - 0.5 > limit * q.inv;
}

std::array<bool, 2> WindowedRotationBound::AbovePair(const PreparedReference& a,
                                                     const std::vector<std::uint8_t>& rows_a,
                                                     const PreparedReference& b,
                                                     const std::vector<std::uint8_t>& rows_b,
                                                     const WindowedQuery& q, double limit) const {
  const auto screenable = [&](const PreparedReference& r) {
    return r.m > 0 && r.m <= max_reference_size_;
  };
  if (!avx512_ || q.n <= 1 || !screenable(a) || !screenable(b)) {
    return {Above(a, rows_a, q, limit), Above(b, rows_b, q, limit)};
  }
  static thread_local std::vector<std::uint16_t> scratch;
  scratch.resize(static_cast<std::size_t>(q.columns + 1) * 2 * detail::kWindowLanes);
  detail::WindowPairInput in;
  in.m_a = a.m;
  in.m_b = b.m;
  in.columns = q.columns;
  in.rows = q.rows.data();
  in.row_stride = q.row_stride;
  in.row_index_a = rows_a.data();
  in.row_index_b = rows_b.data();
  in.zero_row = kSymbolCount * kBands;
  in.offset = q.offset.data();
  int lowest_a = 0, lowest_b = 0;
  detail::WindowScreenPairAvx512(in, scratch.data(), &lowest_a, &lowest_b);
  return {Rejects(a, q, lowest_a, limit), Rejects(b, q, lowest_b, limit)};
}

}  // namespace fp
