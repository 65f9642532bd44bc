// Realistic colours drawn from measured statistics (see the header).
#include "fp/simulation/wall_palette.h"

#include <algorithm>
#include <cstddef>

#include "fp/simulation/colour.h"

namespace fp {

namespace {

// Measured by `scripts/camera-realism --palette` on the 48 photos of
// ../shared/datasets/panoramas (603888 wall-band pixels sampled):
//   saturation deciles  0.000 0.024 0.039 0.059 0.090 0.125 0.169 0.224 0.306 0.506 1.000
//   value deciles       0.000 0.255 0.384 0.475 0.533 0.588 0.651 0.722 0.784 0.847 1.000
//   paint hue, 30° bins from 0 (0.05 < S < 0.4, V > 0.2)
//                       0.273 0.347 0.045 0.014 0.013 0.013 0.084 0.148 0.027 0.009 0.006 0.020
//   saturated share 0.101; their hue, 30° bins
//                       0.104 0.105 0.046 0.000 0.001 0.006 0.127 0.069 0.137 0.239 0.100 0.066
//   std of log(median value) over photos (exposure) 0.353
constexpr std::array<double, 11> kSaturationDeciles = {0.000, 0.024, 0.039, 0.059, 0.090, 0.125,
                                                       0.169, 0.224, 0.306, 0.506, 1.000};
constexpr std::array<double, 11> kValueDeciles = {0.000, 0.255, 0.384, 0.475, 0.533, 0.588,
                                                  0.651, 0.722, 0.784, 0.847, 1.000};
constexpr std::array<double, 12> kPaintHue = {0.273, 0.347, 0.045, 0.014, 0.013, 0.013,
                                              0.084, 0.148, 0.027, 0.009, 0.006, 0.020};
constexpr std::array<double, 12> kSaturatedHue = {0.104, 0.105, 0.046, 0.000, 0.001, 0.006,
                                                  0.127, 0.069, 0.137, 0.239, 0.100, 0.066};

// Paint is the band below the saturated tail (the top 10 % are posters, pictures, equipment):
// saturation quantiles up to 0.88 (S <= 0.47), and from 0.25 (S >= 0.05): a building has few
// paints (realistic_appearance.cpp), and the photos' near-grey pixels are mostly ceilings, floors
// and lamps' glare at the band's edges, not paint. Paint value takes the upper 30 % of the
// measured values: the photos' values include the distance shading and the exposure that the
// renderer applies on top of the paint (× 1/(1 + d/shading_distance), ≈ 0.8 at 2.5 m). Both
// ranges chosen so that the rendered wall band's medians come out near the photos'
// (docs/design.md "Camera realism").
constexpr double kPaintSaturationBottom = 0.25;
constexpr double kPaintSaturationTop = 0.88;
constexpr double kPaintValueBottom = 0.7;

// The quantile u in [0, 1] of a distribution given by its deciles (linear between them).
double Quantile(const std::array<double, 11>& deciles, double u) {
  const double x = std::clamp(u, 0.0, 1.0) * 10.0;
  const std::size_t k = std::min<std::size_t>(9, static_cast<std::size_t>(x));
  return deciles[k] + (x - k) * (deciles[k + 1] - deciles[k]);
}

// A hue (degrees) from a histogram of 30° bins: a bin by its weight, uniform inside it.
double DrawHue(const std::array<double, 12>& bins, std::mt19937& rng) {
  std::discrete_distribution<int> bin(bins.begin(), bins.end());
  std::uniform_real_distribution<double> inside(0.0, 30.0);
  const int b = bin(rng);
  return 30.0 * b + inside(rng);
}

double Uniform(std::mt19937& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

}  // namespace

PaletteRgb DrawPaint(std::mt19937& rng) {
  const double h = DrawHue(kPaintHue, rng);
  const double s =
      Quantile(kSaturationDeciles, Uniform(rng, kPaintSaturationBottom, kPaintSaturationTop));
  const double v = Quantile(kValueDeciles, Uniform(rng, kPaintValueBottom, 1.0));
  return HsvToRgb(h, s, v);
}

PaletteRgb DrawPoster(std::mt19937& rng) {
  const double h = DrawHue(kSaturatedHue, rng);
  const double s = Quantile(kSaturationDeciles, Uniform(rng, 0.9, 1.0));  // S > 0.5
  const double v = Uniform(rng, 0.35, 0.9);
  return HsvToRgb(h, s, v);
}

PaletteRgb DrawFrame(std::mt19937& rng) {
  // Office door frames: white or light-grey paint, grey steel, or wood (hue 20–40°).
  const double kind = Uniform(rng, 0.0, 1.0);
  if (kind < 0.5) return HsvToRgb(40.0, Uniform(rng, 0.0, 0.05), Uniform(rng, 0.85, 0.97));
  if (kind < 0.75) return HsvToRgb(210.0, Uniform(rng, 0.0, 0.08), Uniform(rng, 0.35, 0.6));
  return HsvToRgb(Uniform(rng, 20.0, 40.0), Uniform(rng, 0.35, 0.6), Uniform(rng, 0.35, 0.65));
}

PaletteRgb DrawWindow(std::mt19937& rng) {
  // Daylight through glass is the brightest thing in a room (and clips): nearly white, bluish.
  return HsvToRgb(Uniform(rng, 195.0, 225.0), Uniform(rng, 0.03, 0.15), Uniform(rng, 0.9, 1.0));
}

PaletteRgb DrawFurniture(std::mt19937& rng) {
  // Office furniture: wood laminate (beech, oak, walnut), grey or black plastic and metal,
  // white boards and cabinets.
  const double kind = Uniform(rng, 0.0, 1.0);
  if (kind < 0.4) {
    return HsvToRgb(Uniform(rng, 18.0, 40.0), Uniform(rng, 0.3, 0.6), Uniform(rng, 0.3, 0.75));
  }
  if (kind < 0.7) return HsvToRgb(210.0, Uniform(rng, 0.0, 0.1), Uniform(rng, 0.3, 0.6));
  if (kind < 0.85) return HsvToRgb(0.0, 0.0, Uniform(rng, 0.08, 0.2));
  return HsvToRgb(45.0, Uniform(rng, 0.0, 0.06), Uniform(rng, 0.8, 0.95));
}

}  // namespace fp
