#include "fp/simulation/wall_palette.h"

#include <algorithm>
#include <cstddef>
#include <map>
#include <sstream>
#include <vector>

#include "fp/common/error.h"
#include "fp/common/strict_number.h"
#include "fp/simulation/colour.h"

namespace fp {

namespace {

// Paint is the band below the saturated tail (the top 10 % are posters, pictures, equipment):
// saturation quantiles up to 0.88 (S <= 0.47), and from 0.25 (S >= 0.05): a building has few
// paints (realistic_appearance.cpp), and the photos' near-grey pixels are mostly ceilings, floors
// and lamps' glare at the band's edges, not paint. Paint value takes the upper 30 % of the
// photos' values: the photos' values include the distance shading and the exposure that the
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

// The values of `key` into `out`: exactly N numbers in [0, 1].
template <std::size_t N>
void ReadValues(const std::map<std::string, std::vector<std::string>>& lines,
                const std::string& key, std::array<double, N>& out) {
  const auto it = lines.find(key);
  if (it == lines.end()) throw Error("wall palette statistics: no '" + key + "' line");
  if (it->second.size() != N) {
    throw Error("wall palette statistics: '" + key + "' has " + std::to_string(it->second.size()) +
                " values, not " + std::to_string(N));
  }
  for (std::size_t k = 0; k < N; ++k) {
    double v = 0.0;
    if (ParseStrictNumber(it->second[k], v) != NumberStatus::kOk || v < 0.0 || v > 1.0) {
      throw Error("wall palette statistics: '" + key + "' value '" + it->second[k] +
                  "' is not a number in [0, 1]");
    }
    out[k] = v;
  }
}

}  // namespace

WallPaletteStatistics ParseWallPaletteStatistics(const std::string& text) {
  std::map<std::string, std::vector<std::string>> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    if (key.empty()) continue;
    std::vector<std::string>& values = lines[key];
    while (words >> word) values.push_back(word);
  }
  WallPaletteStatistics s;
  ReadValues(lines, "saturation_deciles", s.saturation_deciles);
  ReadValues(lines, "value_deciles", s.value_deciles);
  ReadValues(lines, "paint_hue", s.paint_hue);
  ReadValues(lines, "saturated_hue", s.saturated_hue);
  return s;
}

const WallPaletteStatistics& RealWallPalette() {
  static const WallPaletteStatistics statistics =
      ParseWallPaletteStatistics(WallPaletteStatisticsText());
  return statistics;
}

PaletteRgb DrawPaint(std::mt19937& rng) {
  const WallPaletteStatistics& p = RealWallPalette();
  const double h = DrawHue(p.paint_hue, rng);
  const double s =
      Quantile(p.saturation_deciles, Uniform(rng, kPaintSaturationBottom, kPaintSaturationTop));
  const double v = Quantile(p.value_deciles, Uniform(rng, kPaintValueBottom, 1.0));
  return HsvToRgb(h, s, v);
}

PaletteRgb DrawPoster(std::mt19937& rng) {
  const WallPaletteStatistics& p = RealWallPalette();
  const double h = DrawHue(p.saturated_hue, rng);
  const double s = Quantile(p.saturation_deciles, Uniform(rng, 0.9, 1.0));  // S > 0.5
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
