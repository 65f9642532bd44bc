// The colours of a realistic world ([world] appearance = realistic): wall paint, posters and
// pictures, door frames, windows and furniture. Paint and posters are drawn from statistics of
// the wall bands (elevations −15°..+15°) of real 360° photos (WallPaletteStatistics, a data file
// that `scripts/camera-realism --palette` writes): real walls are mostly white, grey, cream and
// beige, and a tenth of the band is saturated (S > 0.5): posters, pictures, equipment. Frames,
// windows and furniture have no measured counterpart (the photos are not segmented): their
// ranges are those of common office materials, said where drawn (wall_palette.cpp;
// docs/design.md "Camera realism").
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>

namespace fp {

using PaletteRgb = std::array<std::uint8_t, 3>;

/// What the paints and posters are drawn from: statistics of the wall-band pixels of real photos.
struct WallPaletteStatistics {
  std::array<double, 11> saturation_deciles{};  ///< HSV saturation, 0-1, deciles 0..100 %
  std::array<double, 11> value_deciles{};       ///< HSV value, 0-1
  /// Hue histograms in 30° bins from 0°: of the painted pixels (0.05 < S < 0.4, V > 0.2) and of
  /// the saturated ones (S > 0.5).
  std::array<double, 12> paint_hue{};
  std::array<double, 12> saturated_hue{};
};

/// The text of libfp/simulation/data/wall_palette.txt, compiled in.
const std::string& WallPaletteStatisticsText();

/// The statistics of `text` (the format of wall_palette.txt: '#' comments, then "key value..."
/// lines). Throws fp::Error naming the key for a missing key, a wrong count of values or a value
/// that is not a number in [0, 1].
WallPaletteStatistics ParseWallPaletteStatistics(const std::string& text);

/// WallPaletteStatisticsText(), parsed once.
const WallPaletteStatistics& RealWallPalette();

/// A wall paint: hue from the hue histogram of painted wall pixels, saturation and value from the
/// deciles below the saturated tail.
PaletteRgb DrawPaint(std::mt19937& rng);
/// A poster or picture: a saturated colour, hue from the histogram of saturated pixels.
PaletteRgb DrawPoster(std::mt19937& rng);
/// A door frame: white or grey paint, or wood.
PaletteRgb DrawFrame(std::mt19937& rng);
/// A window seen from inside by day: bright, nearly white, a little blue.
PaletteRgb DrawWindow(std::mt19937& rng);
/// A piece of furniture: wood laminate, grey, black or white.
PaletteRgb DrawFurniture(std::mt19937& rng);

}  // namespace fp
