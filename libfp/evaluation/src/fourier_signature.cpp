#include "fp/evaluation/fourier_signature.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "fp/common/error.h"
#include "fp/sensors/panorama.h"

namespace fp {
namespace {

using Complex = std::complex<double>;

int BandCount(const std::vector<float>& a, int stored_coefficients) {
  if (stored_coefficients <= 0 || a.size() % (2 * static_cast<std::size_t>(stored_coefficients)))
    throw Error("Fourier signature: size " + std::to_string(a.size()) + " is not bands × " +
                std::to_string(stored_coefficients) + " complex coefficients");
  return static_cast<int>(a.size() / (2 * static_cast<std::size_t>(stored_coefficients)));
}

Complex Coefficient(const std::vector<float>& a, int stored, int band, int k) {
  const std::size_t i = 2 * (static_cast<std::size_t>(band) * stored + static_cast<std::size_t>(k));
  return {a[i], a[i + 1]};
}

int UsedCoefficients(int stored, int wanted) {
  return wanted <= 0 ? stored : std::min(stored, wanted);
}

}  // namespace

std::vector<float> FourierSignature(const Panorama& panorama,
                                    const FourierSignatureOptions& options) {
  if (options.bands < 1 || options.coefficients < 2 || options.low_deg >= options.high_deg)
    throw Error("Fourier signature: needs bands >= 1, coefficients >= 2 and low < high");
  if (panorama.image.empty()) throw Error("Fourier signature: empty panorama");
  const int width = panorama.image.cols;
  if (options.coefficients > width / 2)
    throw Error("Fourier signature: more coefficients than the panorama's width allows");
  cv::Mat grey, grey_f;
  cv::cvtColor(panorama.image, grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(grey_f, CV_32F, 1.0 / 255.0);
  // The elevation range in rows, clipped to the image (a cylindrical panorama may be shorter).
  const double top = std::clamp(panorama.ElevationToRow(options.high_deg * M_PI / 180.0), 0.0,
                                static_cast<double>(grey_f.rows));
  const double bottom = std::clamp(panorama.ElevationToRow(options.low_deg * M_PI / 180.0), 0.0,
                                   static_cast<double>(grey_f.rows));
  const double band_rows = (bottom - top) / options.bands;
  if (band_rows < 1.0) throw Error("Fourier signature: the elevation range is not in the image");
  std::vector<float> out;
  out.reserve(2 * static_cast<std::size_t>(options.bands * options.coefficients));
  for (int b = 0; b < options.bands; ++b) {
    const int r0 = static_cast<int>(std::lround(top + b * band_rows));
    const int r1 = std::max(r0 + 1, static_cast<int>(std::lround(top + (b + 1) * band_rows)));
    cv::Mat row;
    cv::reduce(grey_f.rowRange(r0, std::min(r1, grey_f.rows)), row, 0, cv::REDUCE_AVG, CV_32F);
    // Resampled in bearing order (sample i looks at bearing 2πi/W), so that a turn of the robot
    // is a circular shift whatever the camera's column convention.
    cv::Mat signal(1, width, CV_32F);
    for (int i = 0; i < width; ++i) {
      const double c = panorama.geometry.BearingToColumn(2.0 * M_PI * i / width, width) - 0.5;
      const double c0 = std::floor(c), t = c - c0;
      const int a0 = (static_cast<int>(c0) % width + width) % width, a1 = (a0 + 1) % width;
      signal.at<float>(0, i) =
          static_cast<float>((1.0 - t) * row.at<float>(0, a0) + t * row.at<float>(0, a1));
    }
    cv::Mat spectrum;
    cv::dft(signal, spectrum, cv::DFT_COMPLEX_OUTPUT);
    for (int k = 0; k < options.coefficients; ++k) {
      const cv::Vec2f z = spectrum.at<cv::Vec2f>(0, k);
      out.push_back(z[0] / static_cast<float>(width));
      out.push_back(z[1] / static_cast<float>(width));
    }
  }
  return out;
}

double FourierSignatureDistance(const std::vector<float>& a, const std::vector<float>& b,
                                int stored_coefficients, int coefficients) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  if (a.size() != b.size()) throw Error("Fourier signature sizes differ");
  const int bands = BandCount(a, stored_coefficients);
  const int used = UsedCoefficients(stored_coefficients, coefficients);
  // The paper's dissimilarity: the DC term (the band's mean grey) included and nothing normalised.
  // Dividing by the DC term would cancel exposure, but it ranks real photos worse
  // (apps/fp-eval/README.md).
  double sum = 0.0;
  for (int band = 0; band < bands; ++band) {
    for (int k = 0; k < used; ++k) {
      sum += std::abs(std::abs(Coefficient(a, stored_coefficients, band, k)) -
                      std::abs(Coefficient(b, stored_coefficients, band, k)));
    }
  }
  return sum;
}

double FourierSignatureHeading(const std::vector<float>& query, const std::vector<float>& reference,
                               int stored_coefficients, int coefficients) {
  if (query.empty() || reference.empty() || query.size() != reference.size())
    throw Error("Fourier signature heading: signatures of different sizes");
  const int bands = BandCount(query, stored_coefficients);
  const int used = UsedCoefficients(stored_coefficients, coefficients);
  // Q_k = e^{ikθ} R_k for a turn θ: the cross spectrum C_k = Σ_bands Q_k R̄_k, and θ maximises
  // Σ_k Re(C_k e^{−ikθ}), the circular cross-correlation of the signals band-passed to the
  // first harmonics. The first harmonic alone is unique but coarse; the others sharpen it. A
  // grid of 0.25° then a parabola through the best three samples (a 1-D search the size of a
  // few thousand complex products; no closed form for K > 1).
  std::vector<Complex> cross(static_cast<std::size_t>(used), Complex(0.0, 0.0));
  for (int band = 0; band < bands; ++band) {
    for (int k = 1; k < used; ++k) {
      cross[static_cast<std::size_t>(k)] +=
          Coefficient(query, stored_coefficients, band, k) *
          std::conj(Coefficient(reference, stored_coefficients, band, k));
    }
  }
  const auto score = [&](double theta) {
    double s = 0.0;
    for (int k = 1; k < used; ++k)
      s += (cross[static_cast<std::size_t>(k)] * std::polar(1.0, -k * theta)).real();
    return s;
  };
  constexpr int kSteps = 1440;
  const double step = 2.0 * M_PI / kSteps;
  int best = 0;
  double best_score = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSteps; ++i) {
    const double s = score(i * step);
    if (s > best_score) best_score = s, best = i;
  }
  const double sm = score((best - 1) * step), sp = score((best + 1) * step);
  const double curvature = sm - 2.0 * best_score + sp;
  const double offset = curvature < 0.0 ? 0.5 * (sm - sp) / curvature : 0.0;
  const double theta = (best + offset) * step;
  return std::remainder(theta, 2.0 * M_PI);
}

}  // namespace fp
