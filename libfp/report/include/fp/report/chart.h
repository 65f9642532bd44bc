// What makes a picture readable (topo-slam's map.png and entropy.png, fp-calibrate's plot):
// linear axes with round tick values and their labels, axis names with units, a legend, drawn
// with OpenCV. A Chart maps data coordinates into a pixel rectangle of an image, y up.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fp {

/// About `target` round values (1, 2 or 5 × 10^k apart) covering [lo, hi]; at least lo and
/// hi's neighbourhood when lo == hi.
std::vector<double> NiceTicks(double lo, double hi, int target);

/// A tick label: the value with no more decimals than the step between ticks needs.
std::string TickLabel(double value, double step);

/// The text of the pictures: its font scale and thickness (legible at 100 % on a screen and in
/// a report), and the line height a row of it takes (pixels).
inline constexpr double kTextScale = 0.55;
inline constexpr double kTickTextScale = 0.5;
inline constexpr int kTextRow = 22;

/// One entry of a legend: a short line, a filled dot, a ring or a filled box of `colour` (BGR),
/// then `label`.
struct LegendEntry {
  enum class Mark { kLine, kDot, kRing, kBox };
  std::string label;
  cv::Scalar colour;
  Mark mark = Mark::kLine;
};

/// The rows `entries` take when wrapped to `width` pixels (at least 1 for any entry).
int LegendRows(const std::vector<LegendEntry>& entries, int width);
/// Draws `entries` from the top left of `area`, wrapped onto as many rows of kTextRow as its
/// width needs (an entry is never cut: one wider than the area gets a row of its own); returns
/// the rows drawn.
int DrawLegend(cv::Mat& img, cv::Rect area, const std::vector<LegendEntry>& entries);
/// A title (bold, a little larger than the text) with its baseline at `origin`.
void DrawTitle(cv::Mat& img, const std::string& text, cv::Point origin);
/// Text at `origin` (its baseline) in the pictures' font, `scale` kTextScale unless given.
void DrawText(cv::Mat& img, const std::string& text, cv::Point origin,
              const cv::Scalar& colour = cv::Scalar(0, 0, 0), double scale = kTextScale);

class Chart {
 public:
  /// Data x in [x_lo, x_hi] and y in [y_lo, y_hi] map onto `area` (pixels) of `img`.
  Chart(cv::Mat& img, cv::Rect area, double x_lo, double x_hi, double y_lo, double y_hi);

  /// The pixel of data point (x, y).
  cv::Point At(double x, double y) const;
  /// The same, not rounded (for affine maps of whole images onto the chart).
  cv::Point2d Project(double x, double y) const;
  /// The frame, the ticks with their labels on the left and bottom edges, and the axis names
  /// (with their units, e.g. "x (m)") beside them.
  void DrawAxes(const std::string& x_name, const std::string& y_name, int ticks = 6) const;
  /// A polyline through the data points.
  void Polyline(const std::vector<cv::Point2d>& points, const cv::Scalar& colour,
                int thickness = 1) const;
  /// A horizontal line across the chart at data y, labelled at its right end.
  void HorizontalLine(double y, const cv::Scalar& colour, const std::string& label) const;

  const cv::Rect& area() const { return area_; }

 private:
  cv::Mat& img_;
  cv::Rect area_;
  double x_lo_, x_hi_, y_lo_, y_hi_;
};

}  // namespace fp
