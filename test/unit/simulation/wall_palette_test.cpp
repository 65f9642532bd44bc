#include "fp/simulation/wall_palette.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "fp/common/error.h"

namespace fp {
namespace {

TEST(WallPalette, TheCompiledInStatisticsAreDecilesAndHistograms) {
  const WallPaletteStatistics& s = RealWallPalette();
  for (const auto* deciles : {&s.saturation_deciles, &s.value_deciles}) {
    EXPECT_EQ((*deciles)[0], 0.0);
    EXPECT_EQ((*deciles)[10], 1.0);
    for (std::size_t k = 1; k < deciles->size(); ++k) EXPECT_LE((*deciles)[k - 1], (*deciles)[k]);
  }
  for (const auto* hist : {&s.paint_hue, &s.saturated_hue}) {
    double sum = 0.0;
    for (double x : *hist) sum += x;
    EXPECT_NEAR(sum, 1.0, 0.01);  // written to three decimals
  }
  // Real walls are mostly warm whites and greys: the first two 30° bins hold most paint.
  EXPECT_GT(s.paint_hue[0] + s.paint_hue[1], 0.5);
}

TEST(WallPalette, AMalformedFileNamesTheKey) {
  const std::string good = WallPaletteStatisticsText();
  EXPECT_NO_THROW(ParseWallPaletteStatistics(good));
  const auto message = [](const std::string& text) {
    try {
      ParseWallPaletteStatistics(text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string missing = good;
  missing.replace(missing.find("paint_hue"), 9, "paint_hux");
  EXPECT_NE(message(missing).find("no 'paint_hue' line"), std::string::npos) << message(missing);
  std::string short_row = good;
  short_row.replace(short_row.find(" 1.000\n"), 7, "\n");
  EXPECT_NE(message(short_row).find("'saturation_deciles' has 10 values, not 11"),
            std::string::npos)
      << message(short_row);
  std::string wrong = good;
  wrong.replace(wrong.find("0.024"), 5, "0.02x");
  EXPECT_NE(message(wrong).find("'0.02x' is not a number in [0, 1]"), std::string::npos)
      << message(wrong);
}

TEST(WallPalette, PaintsAreDrawnFromTheStatistics) {
  std::mt19937 rng(3);
  int pale = 0;
  for (int i = 0; i < 200; ++i) {
    const PaletteRgb c = DrawPaint(rng);
    const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
    pale += hi - lo < 0.5 * hi ? 1 : 0;  // saturation below 0.5
  }
  EXPECT_GT(pale, 180);  // paint is drawn below the saturated tail
}

}  // namespace
}  // namespace fp
