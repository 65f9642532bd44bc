#include "fp/sensors/vision_features.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "fp/common/error.h"

namespace fp {

namespace {
constexpr double kDeg = M_PI / 180.0;
// The median absolute deviation times this estimates the standard deviation of normal data.
constexpr double kMadToSigma = 1.4826;

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

int Wrap(int i, int n) {
  return ((i % n) + n) % n;
}

// An edge's appearance: its signed gradient down the band, in `cells` equal runs of rows
// (averaged over the edge's column and its two neighbours, which the sub-column peak straddles),
// scaled to unit length. Where along its height an edge is strong (a door frame over the whole
// band, a table's leg only low, a window's frame only high) and its sign survive a change of
// exposure (the gradient is of the log intensity) and of the light's strength (the scale).
Appearance VerticalProfile(const cv::Mat& dx, int column, int cells) {
  const int w = dx.cols;
  std::vector<float> a(static_cast<std::size_t>(cells));
  double norm = 0.0;
  for (int k = 0; k < cells; ++k) {
    const int r0 = k * dx.rows / cells;
    const int r1 = std::max(r0 + 1, (k + 1) * dx.rows / cells);
    double sum = 0.0;
    for (int r = r0; r < r1; ++r) {
      const float* row = dx.ptr<float>(r);
      for (int d = -1; d <= 1; ++d) sum += row[Wrap(column + d, w)];
    }
    const double mean = sum / (3.0 * (r1 - r0));
    a[static_cast<std::size_t>(k)] = static_cast<float>(mean);
    norm += mean * mean;
  }
  norm = std::sqrt(norm);
  for (int k = 0; k < cells; ++k) {
    a[k] = norm > 1e-12 ? static_cast<float>(a[k] / norm) : 0.0f;
  }
  return Appearance(std::move(a));
}
}  // namespace

const OptionTable<VisionOptions>& VisionOptions::Table() {
  using O = VisionOptions;
  const OptionRange band = Interval('(', -90, 90, ')');
  const OptionRange fraction = Interval('[', 0, 1, ']');
  static const OptionTable<O> table{{
      RealKey("band_low_deg", &O::band_low_deg, band),
      RealKey("band_high_deg", &O::band_high_deg, band),
      IntegerKey("work_width", &O::work_width),
      BoolKey("vertical_edges", &O::vertical_edges),
      BoolKey("hue_patches", &O::hue_patches),
      BoolKey("log_intensity", &O::log_intensity),
      BoolKey("signed_column_sum", &O::signed_column_sum),
      BoolKey("adaptive_threshold", &O::adaptive_threshold),
      RealKey("edge_mad_factor", &O::edge_mad_factor, AtLeast(0)),
      RealKey("edge_min_threshold", &O::edge_min_threshold, Above(0)),
      RealKey("edge_nms_deg", &O::edge_nms_deg, Interval('[', 0, 90, ')')),
      IntegerKey("edge_max", &O::edge_max, AtLeast(0), "0 = no limit"),
      BoolKey("white_balance", &O::white_balance),
      RealKey("hue_min_saturation", &O::hue_min_saturation, fraction),
      RealKey("hue_relative_saturation", &O::hue_relative_saturation, AtLeast(0)),
      RealKey("hue_saturation_cap", &O::hue_saturation_cap, fraction),
      RealKey("hue_min_value", &O::hue_min_value, fraction),
      RealKey("hue_max_value", &O::hue_max_value, fraction),
      RealKey("hue_column_fraction", &O::hue_column_fraction, Interval('(', 0, 1, ']')),
      RealKey("hue_merge_gap_deg", &O::hue_merge_gap_deg, AtLeast(0)),
      RealKey("hue_min_width_deg", &O::hue_min_width_deg, AtLeast(0)),
      IntegerKey("hue_max", &O::hue_max, AtLeast(0), "0 = no limit"),
      BoolKey("appearance", &O::appearance),
      IntegerKey("appearance_cells", &O::appearance_cells, Interval('[', 1, kMaxAppearance, ']')),
      BoolKey("lower_band", &O::lower_band),
      RealKey("lower_band_low_deg", &O::lower_band_low_deg, band),
      RealKey("lower_band_high_deg", &O::lower_band_high_deg, band),
      IntegerKey("band_layers", &O::band_layers, Interval('[', 1, kMaxBandLayers, ']')),
      RealKey("band_layer_step_deg", &O::band_layer_step_deg, Above(0)),
  }};
  return table;
}

void VisionOptions::Validate() const {
  Table().Validate(*this);
  Table().RequireBelow(*this, "band_low_deg", "band_high_deg");
  if (lower_band) {
    Table().RequireBelow(*this, "lower_band_low_deg", "lower_band_high_deg");
    Table().RequireAtMost(*this, "lower_band_high_deg", "band_low_deg");
  }
  if (band_layers > 1) {
    // The outermost layers' bands must stay inside the image's (-90°, 90°).
    const double up = (band_layers / 2) * band_layer_step_deg;
    const double down = ((band_layers - 1) / 2) * band_layer_step_deg;
    const double top = band_high_deg + up;
    const double bottom = (lower_band ? lower_band_low_deg : band_low_deg) - down;
    if (!(top < 90.0) || !(bottom > -90.0)) {
      char range[64];
      std::snprintf(range, sizeof range, "%g...%g deg", bottom, top);
      Table().Reject(*this, "band_layers",
                     "with band_layer_step_deg=" + Table().Text(*this, "band_layer_step_deg") +
                         " moves the bands to " + range + ", outside (-90, 90)");
    }
  }
  if (work_width != 0 && work_width < 64) Table().Reject(*this, "work_width", "must be 0 or >= 64");
  Table().RequireBelow(*this, "hue_min_value", "hue_max_value");
}

VisionOptions NaiveVisionOptions() {
  VisionOptions o;
  o.band_low_deg = -89.0;
  o.band_high_deg = 89.0;
  o.log_intensity = false;
  o.signed_column_sum = false;
  o.adaptive_threshold = false;
  o.edge_min_threshold = 20.0;  // the UncertaintyModel's default edge low bound
  o.edge_nms_deg = 0.0;
  o.edge_max = 0;
  o.white_balance = false;
  o.hue_min_saturation = 0.1;
  o.hue_relative_saturation = 0.0;
  o.hue_min_value = 0.0;
  o.hue_max_value = 1.0;
  o.hue_column_fraction = 0.3;
  o.hue_merge_gap_deg = 0.0;
  o.hue_min_width_deg = 0.0;
  o.hue_max = 0;
  o.appearance = false;
  return o;
}

VisionFeatureExtractor::VisionFeatureExtractor(VisionOptions options, UncertaintyModel model)
    : options_(options), model_(model) {
  options_.Validate();
  model_.Validate();
  if (options_.lower_band) {
    VisionOptions lower = options_;
    lower.band_low_deg = options_.lower_band_low_deg;
    lower.band_high_deg = options_.lower_band_high_deg;
    lower.lower_band = false;
    lower.band_layers = 1;
    lower_ = std::make_shared<const VisionFeatureExtractor>(lower, model_);
  }
  for (int k = 1; k < options_.band_layers; ++k) {
    const double shift = BandLayerOffsetDeg(k, options_.band_layer_step_deg);
    VisionOptions layer = options_;
    layer.band_layers = 1;
    layer.band_low_deg += shift;
    layer.band_high_deg += shift;
    layer.lower_band_low_deg += shift;
    layer.lower_band_high_deg += shift;
    layers_.push_back(std::make_shared<const VisionFeatureExtractor>(layer, model_));
  }
}

double BandLayerOffsetDeg(int layer, double step_deg) {
  if (layer <= 0) return 0.0;
  return layer % 2 == 1 ? ((layer + 1) / 2) * step_deg : -(layer / 2) * step_deg;
}

cv::Mat VisionFeatureExtractor::Band(const Panorama& pano) const {
  const int h = pano.image.rows;
  int top = static_cast<int>(std::floor(pano.ElevationToRow(options_.band_high_deg * kDeg)));
  int bottom = static_cast<int>(std::ceil(pano.ElevationToRow(options_.band_low_deg * kDeg)));
  top = std::clamp(top, 0, h - 1);
  bottom = std::clamp(bottom, top + 1, h);
  cv::Mat band = pano.image.rowRange(top, bottom);
  if (options_.work_width > 0 && options_.work_width < pano.image.cols) {
    const double scale = static_cast<double>(options_.work_width) / pano.image.cols;
    const int rows = std::max(1, static_cast<int>(std::lround(band.rows * scale)));
    cv::Mat small;
    cv::resize(band, small, cv::Size(options_.work_width, rows), 0, 0, cv::INTER_AREA);
    return small;
  }
  return band.clone();
}

std::vector<Feature> VisionFeatureExtractor::Extract(const Panorama& panorama) const {
  // With several bands (the lower band, band layers), the panorama is shrunk once for all of them:
  // each would otherwise shrink its own crop of the full image, 20 crops with photos.ini, most at a
  // ratio of rows that is not the columns' (a slower resize; docs/results.md "Camera features"). A
  // band's rows then differ from its own crop's by at most a row of the shrunk image, so one band
  // keeps its own shrink: the robot camera's fingerprints, and the maps made of them, are those of
  // its own crop. The shrunk panorama is work_width wide, so this recursion is one level deep.
  const bool several_bands = lower_ != nullptr || !layers_.empty();
  if (several_bands && options_.work_width > 0 && panorama.image.cols > options_.work_width) {
    return Extract(ShrinkPanorama(panorama, options_.work_width));
  }
  std::vector<Feature> all;
  if (options_.vertical_edges) all = ExtractEdges(panorama);
  if (options_.hue_patches) {
    auto hues = ExtractHues(panorama);
    all.insert(all.end(), hues.begin(), hues.end());
  }
  if (lower_) {
    for (Feature f : lower_->Extract(panorama)) {
      f.ring = 1;
      all.push_back(std::move(f));
    }
  }
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    const int layer = static_cast<int>(k) + 1;
    for (Feature f : layers_[k]->Extract(panorama)) {
      f.ring = static_cast<std::uint8_t>(BandRing(layer, f.ring == 1));
      all.push_back(std::move(f));
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Feature& a, const Feature& b) { return a.bearing < b.bearing; });
  return all;
}

std::vector<Feature> VisionFeatureExtractor::ExtractEdges(const Panorama& pano) const {
  std::vector<Feature> out;
  if (pano.image.empty()) return out;
  const cv::Mat band = Band(pano);
  const int w = band.cols;
  cv::Mat grey, f;
  cv::cvtColor(band, grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(f, CV_32F);
  if (options_.log_intensity) {
    f += 1.0f;
    cv::log(f, f);
    f *= 64.0f;
  }
  cv::Mat dx;
  // BORDER_WRAP is not supported by Sobel; pad the seam by hand so the 0°/360° column is fine.
  cv::Mat padded;
  cv::copyMakeBorder(f, padded, 1, 1, 1, 1, cv::BORDER_REFLECT);
  padded.col(1).copyTo(padded.col(padded.cols - 1));
  padded.col(padded.cols - 2).copyTo(padded.col(0));
  cv::Sobel(padded, dx, CV_32F, 1, 0, 3, 0.25);  // 0.25: a step of D gives ~D per column
  dx = dx(cv::Rect(1, 1, w, band.rows));
  if (!options_.signed_column_sum) dx = cv::abs(dx);
  cv::Mat profile_m;
  cv::reduce(dx, profile_m, 0, cv::REDUCE_AVG, CV_64F);
  std::vector<double> profile(w);
  for (int c = 0; c < w; ++c) profile[c] = std::abs(profile_m.at<double>(0, c));

  double threshold = options_.edge_min_threshold;
  if (options_.adaptive_threshold) {
    const double med = Median(profile);
    std::vector<double> dev(w);
    for (int c = 0; c < w; ++c) dev[c] = std::abs(profile[c] - med);
    const double mad = kMadToSigma * Median(dev);
    threshold = std::max(threshold, med + options_.edge_mad_factor * mad);
  }
  double mean = 0.0;
  for (double p : profile) mean += p;
  mean /= w;
  const UncertaintyBounds bounds{threshold, threshold + std::max(mean, 1e-6), model_.edge.min_u,
                                 model_.edge.max_u};

  const int half = static_cast<int>(std::lround(options_.edge_nms_deg * kDeg / (2 * M_PI) * w));
  struct Peak {
    double column;
    double value;
  };
  std::vector<Peak> peaks;
  for (int c = 0; c < w; ++c) {
    const double v = profile[c];
    if (v <= threshold) continue;
    bool is_max = v > profile[Wrap(c - 1, w)] && v >= profile[Wrap(c + 1, w)];
    for (int d = 2; d <= half && is_max; ++d) {
      is_max = v > profile[Wrap(c - d, w)] && v >= profile[Wrap(c + d, w)];
    }
    if (!is_max) continue;
    // Sub-column position from a parabola through the peak and its neighbours.
    const double l = profile[Wrap(c - 1, w)], r = profile[Wrap(c + 1, w)];
    const double denom = l - 2 * v + r;
    const double shift = std::abs(denom) > 1e-12 ? std::clamp(0.5 * (l - r) / denom, -0.5, 0.5) : 0;
    peaks.push_back({c + shift, v});
  }
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const Peak& a, const Peak& b) { return a.value > b.value; });
  if (options_.edge_max > 0 && static_cast<int>(peaks.size()) > options_.edge_max) {
    peaks.resize(options_.edge_max);
  }
  for (const Peak& p : peaks) {
    Feature fe;
    if (options_.appearance) {
      fe.appearance = VerticalProfile(dx, Wrap(static_cast<int>(std::lround(p.column)), w),
                                      options_.appearance_cells);
    }
    fe.symbol = 'v';
    fe.bearing = pano.geometry.ColumnToBearing(p.column, w);
    fe.value = p.value;
    fe.u = bounds.Evaluate(p.value);
    out.push_back(fe);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Feature& a, const Feature& b) { return a.bearing < b.bearing; });
  return out;
}

namespace {

// Grey world over the usable pixels (not black, not blown out): each channel's gain makes its
// mean the grey mean; gains are bounded so a truly coloured room keeps some colour.
void GreyWorldBalance(const VisionOptions& o, cv::Mat& f) {
  cv::Mat maxc;
  {
    std::vector<cv::Mat> ch;
    cv::split(f, ch);
    maxc = cv::max(cv::max(ch[0], ch[1]), ch[2]);
  }
  const cv::Mat usable = (maxc > o.hue_min_value) & (maxc < o.hue_max_value);
  if (cv::countNonZero(usable) > 0) {
    const cv::Scalar m = cv::mean(f, usable);
    const double grey = (m[0] + m[1] + m[2]) / 3.0;
    cv::Scalar gain;
    for (int k = 0; k < 3; ++k) gain[k] = m[k] > 1e-6 ? std::clamp(grey / m[k], 0.5, 2.0) : 1.0;
    cv::multiply(f, gain, f);
    cv::min(f, 1.0, f);
  }
}

// The saturation below which a pixel has no hue: the absolute floor, raised to a multiple of the
// band's median saturation (capped) when hue_relative_saturation > 0.
double MinSaturation(const VisionOptions& o, const cv::Mat& hsv) {
  double min_saturation = o.hue_min_saturation;
  if (o.hue_relative_saturation > 0.0) {
    std::vector<double> sats;
    sats.reserve(static_cast<std::size_t>(hsv.cols) * hsv.rows);
    for (int r = 0; r < hsv.rows; ++r) {
      const cv::Vec3f* row = hsv.ptr<cv::Vec3f>(r);
      for (int c = 0; c < hsv.cols; ++c) {
        if (row[c][2] >= o.hue_min_value && row[c][2] <= o.hue_max_value) {
          sats.push_back(row[c][1]);
        }
      }
    }
    min_saturation = std::max(
        min_saturation, std::min(o.hue_relative_saturation * Median(sats), o.hue_saturation_cap));
  }
  return min_saturation;
}

// Per column and hue bin: the number of coloured pixels and the sum of their saturations.
struct ColumnHues {
  std::vector<std::array<int, kHueBins>> counts;
  std::vector<std::array<double, kHueBins>> sat;
};

ColumnHues CountColumnHues(const VisionOptions& o, const cv::Mat& hsv, double min_saturation) {
  const int w = hsv.cols, h = hsv.rows;
  ColumnHues hues{std::vector<std::array<int, kHueBins>>(w),
                  std::vector<std::array<double, kHueBins>>(w)};
  for (auto& c : hues.counts) c.fill(0);
  for (auto& s : hues.sat) s.fill(0.0);
  for (int r = 0; r < h; ++r) {
    const cv::Vec3f* row = hsv.ptr<cv::Vec3f>(r);
    for (int c = 0; c < w; ++c) {
      const float hue = row[c][0], s = row[c][1], v = row[c][2];
      if (s < min_saturation || v < o.hue_min_value || v > o.hue_max_value) {
        continue;
      }
      const int bin =
          static_cast<int>(std::floor((hue + 0.5 * kHueBinDeg) / kHueBinDeg)) % kHueBins;
      ++hues.counts[c][bin];
      hues.sat[c][bin] += s;
    }
  }
  return hues;
}

// Each column's dominant bin if it has at least `need` pixels, or -1.
std::vector<int> DominantBins(const ColumnHues& hues, int need) {
  const int w = static_cast<int>(hues.counts.size());
  std::vector<int> col_bin(w, -1);
  for (int c = 0; c < w; ++c) {
    const auto it = std::max_element(hues.counts[c].begin(), hues.counts[c].end());
    if (*it >= need) col_bin[c] = static_cast<int>(it - hues.counts[c].begin());
  }
  return col_bin;
}

// Bridges gaps of at most `gap` columns without a bin between columns of the same bin.
void BridgeGaps(int gap, std::vector<int>& col_bin) {
  const int w = static_cast<int>(col_bin.size());
  std::vector<int> bridged = col_bin;
  for (int c = 0; c < w; ++c) {
    if (col_bin[c] < 0) continue;
    for (int d = 2; d <= gap + 1; ++d) {
      if (col_bin[Wrap(c + d, w)] == col_bin[c]) {
        bool empty_between = true;
        for (int k = 1; k < d; ++k) empty_between &= col_bin[Wrap(c + k, w)] < 0;
        if (empty_between) {
          for (int k = 1; k < d; ++k) bridged[Wrap(c + k, w)] = col_bin[c];
        }
        break;
      }
    }
  }
  col_bin = bridged;
}

struct HuePatch {
  int bin;
  double first;
  int width;
  double saturation;
};

// Runs of one bin, circularly: they start after a change of bin, so that a run across the
// 0/360 seam stays one patch.
std::vector<HuePatch> HueRuns(const std::vector<int>& col_bin) {
  const int w = static_cast<int>(col_bin.size());
  int start = -1;
  for (int c = 0; c < w; ++c) {
    if (col_bin[c] != col_bin[Wrap(c - 1, w)]) {
      start = c;
      break;
    }
  }
  std::vector<HuePatch> patches;
  if (start < 0) {  // the whole circle is one bin (or none)
    if (col_bin[0] >= 0) patches.push_back({col_bin[0], 0.0, w, 0.0});
  } else {
    int c = start;
    for (int done = 0; done < w;) {
      const int bin = col_bin[c];
      int len = 0;
      while (len < w - done && col_bin[Wrap(c + len, w)] == bin) ++len;
      if (bin >= 0) patches.push_back({bin, static_cast<double>(c), len, 0.0});
      done += len;
      c = Wrap(c + len, w);
    }
  }
  return patches;
}

// The patches at least `min_width` columns wide, each with the mean saturation of its pixels.
std::vector<HuePatch> WidePatches(const std::vector<HuePatch>& patches, int min_width,
                                  const ColumnHues& hues) {
  const int w = static_cast<int>(hues.counts.size());
  std::vector<HuePatch> kept;
  for (HuePatch p : patches) {
    if (p.width < min_width) continue;
    double s = 0.0;
    int n = 0;
    for (int k = 0; k < p.width; ++k) {
      const int c = Wrap(static_cast<int>(p.first) + k, w);
      s += hues.sat[c][p.bin];
      n += hues.counts[c][p.bin];
    }
    p.saturation = n > 0 ? s / n : 0.0;
    kept.push_back(p);
  }
  return kept;
}

}  // namespace

std::vector<Feature> VisionFeatureExtractor::ExtractHues(const Panorama& pano) const {
  std::vector<Feature> out;
  if (pano.image.empty()) return out;
  const cv::Mat band = Band(pano);
  const int w = band.cols, h = band.rows;
  cv::Mat f;
  band.convertTo(f, CV_32F, 1.0 / 255.0);
  if (options_.white_balance) GreyWorldBalance(options_, f);
  cv::Mat hsv;
  cv::cvtColor(f, hsv, cv::COLOR_BGR2HSV);  // float: H in [0, 360), S and V in [0, 1]

  const double min_saturation = MinSaturation(options_, hsv);
  const ColumnHues hues = CountColumnHues(options_, hsv, min_saturation);
  const int need = std::max(1, static_cast<int>(std::ceil(options_.hue_column_fraction * h)));
  std::vector<int> col_bin = DominantBins(hues, need);
  const int gap = static_cast<int>(std::lround(options_.hue_merge_gap_deg * kDeg / (2 * M_PI) * w));
  if (gap > 0) BridgeGaps(gap, col_bin);
  const std::vector<HuePatch> patches = HueRuns(col_bin);
  const int min_width = std::max(
      1, static_cast<int>(std::lround(options_.hue_min_width_deg * kDeg / (2 * M_PI) * w)));
  std::vector<HuePatch> kept = WidePatches(patches, min_width, hues);
  std::stable_sort(kept.begin(), kept.end(),
                   [](const HuePatch& a, const HuePatch& b) { return a.width > b.width; });
  if (options_.hue_max > 0 && static_cast<int>(kept.size()) > options_.hue_max) {
    kept.resize(options_.hue_max);
  }
  for (const HuePatch& p : kept) {
    Feature fe;
    fe.symbol = HueSymbol(p.bin);
    fe.bearing = pano.geometry.ColumnToBearing(p.first + 0.5 * (p.width - 1), w);
    fe.value = p.saturation;
    fe.u = model_.ForFeature(fe.symbol, fe.value);
    out.push_back(fe);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Feature& a, const Feature& b) { return a.bearing < b.bearing; });
  return out;
}

}  // namespace fp
