// The colours of a realistic world ([world] appearance = realistic): wall paint, posters and
// pictures, door frames, windows and furniture. Paint and posters are drawn from statistics
// measured on the wall bands (elevations −15°..+15°) of the 48 real 360° photos of
// ../shared/datasets/panoramas by `scripts/camera-realism --palette`: real walls are mostly
// white, grey, cream and beige (saturation median 0.13, 90 % below 0.51; hues of the painted
// pixels 62 % in 0–60°, 23 % in 180–240°), and 10 % of the band is saturated (S > 0.5): posters,
// pictures, equipment. Frames, windows and furniture have no measured counterpart (the photos
// are not segmented): their ranges are those of common office materials, said where drawn
// (wall_palette.cpp; docs/design.md "Camera realism").
#pragma once

#include <array>
#include <cstdint>
#include <random>

namespace fp {

using PaletteRgb = std::array<std::uint8_t, 3>;

/// A wall paint: hue from the measured hue histogram of painted wall pixels, saturation and
/// value from the measured deciles below the saturated tail.
PaletteRgb DrawPaint(std::mt19937& rng);
/// A poster or picture: a saturated colour, hue from the measured histogram of saturated pixels.
PaletteRgb DrawPoster(std::mt19937& rng);
/// A door frame: white or grey paint, or wood.
PaletteRgb DrawFrame(std::mt19937& rng);
/// A window seen from inside by day: bright, nearly white, a little blue.
PaletteRgb DrawWindow(std::mt19937& rng);
/// A piece of furniture: wood laminate, grey, black or white.
PaletteRgb DrawFurniture(std::mt19937& rng);

}  // namespace fp
