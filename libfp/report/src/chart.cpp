#include "fp/report/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace fp {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(0, 0, 0);

int TextWidth(const std::string& text, double scale) {
  int base = 0;
  return cv::getTextSize(text, kFont, scale, 1, &base).width;
}

// An entry's width in a legend: its mark, a gap, its label and the gap to the next.
int EntryWidth(const LegendEntry& e) {
  return 26 + TextWidth(e.label, kTextScale) + 20;
}

// The row of each entry when wrapped to `width`.
std::vector<int> LegendLayout(const std::vector<LegendEntry>& entries, int width) {
  std::vector<int> row;
  int r = 0, x = 0;
  for (const LegendEntry& e : entries) {
    const int w = EntryWidth(e);
    if (x > 0 && x + w - 20 > width) ++r, x = 0;
    row.push_back(r);
    x += w;
  }
  return row;
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int target) {
  if (!(hi > lo)) {
    const double pad = std::max(1.0, std::abs(lo) * 0.1);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string TickLabel(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", std::clamp(decimals, 0, 6), value);
  return buf;
}

int LegendRows(const std::vector<LegendEntry>& entries, int width) {
  const std::vector<int> row = LegendLayout(entries, width);
  return row.empty() ? 0 : row.back() + 1;
}

int DrawLegend(cv::Mat& img, cv::Rect area, const std::vector<LegendEntry>& entries) {
  const std::vector<int> row = LegendLayout(entries, area.width);
  int x = area.x, current = 0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    if (row[i] != current) current = row[i], x = area.x;
    const int baseline = area.y + 16 + current * kTextRow;
    const cv::Point mid{x + 10, baseline - 5};
    switch (e.mark) {
      case LegendEntry::Mark::kLine:
        cv::line(img, {x, mid.y}, {x + 20, mid.y}, e.colour, 3, cv::LINE_AA);
        break;
      case LegendEntry::Mark::kDot:
        cv::circle(img, mid, 6, e.colour, cv::FILLED, cv::LINE_AA);
        break;
      case LegendEntry::Mark::kRing:
        cv::circle(img, mid, 7, e.colour, 2, cv::LINE_AA);
        break;
      case LegendEntry::Mark::kBox:
        cv::rectangle(img, {x + 2, mid.y - 7}, {x + 18, mid.y + 7}, e.colour, cv::FILLED);
        cv::rectangle(img, {x + 2, mid.y - 7}, {x + 18, mid.y + 7}, kInk, 1);
        break;
    }
    DrawText(img, e.label, {x + 26, baseline});
    x += EntryWidth(e);
  }
  return entries.empty() ? 0 : row.back() + 1;
}

void DrawTitle(cv::Mat& img, const std::string& text, cv::Point origin) {
  cv::putText(img, text, origin, kFont, 0.65, kInk, 2, cv::LINE_AA);
}

void DrawText(cv::Mat& img, const std::string& text, cv::Point origin, const cv::Scalar& colour,
              double scale) {
  cv::putText(img, text, origin, kFont, scale, colour, 1, cv::LINE_AA);
}

Chart::Chart(cv::Mat& img, cv::Rect area, double x_lo, double x_hi, double y_lo, double y_hi)
    : img_(img),
      area_(area),
      x_lo_(x_lo),
      x_hi_(x_hi > x_lo ? x_hi : x_lo + 1.0),
      y_lo_(y_lo),
      y_hi_(y_hi > y_lo ? y_hi : y_lo + 1.0) {}

cv::Point2d Chart::Project(double x, double y) const {
  const double fx = (x - x_lo_) / (x_hi_ - x_lo_), fy = (y - y_lo_) / (y_hi_ - y_lo_);
  return {area_.x + fx * area_.width, area_.y + area_.height - fy * area_.height};
}

cv::Point Chart::At(double x, double y) const {
  const cv::Point2d p = Project(x, y);
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

void Chart::DrawAxes(const std::string& x_name, const std::string& y_name, int ticks) const {
  cv::rectangle(img_, area_, kInk, 1);
  const auto draw = [&](bool horizontal) {
    const double lo = horizontal ? x_lo_ : y_lo_, hi = horizontal ? x_hi_ : y_hi_;
    const std::vector<double> values = NiceTicks(lo, hi, ticks);
    const double step = values.size() > 1 ? values[1] - values[0] : 1.0;
    for (const double v : values) {
      if (v < lo - 1e-9 * step || v > hi + 1e-9 * step) continue;
      const std::string text = TickLabel(v, step);
      int base = 0;
      const cv::Size size = cv::getTextSize(text, kFont, kTickTextScale, 1, &base);
      if (horizontal) {
        const cv::Point p = At(v, y_lo_);
        cv::line(img_, p, {p.x, p.y - 5}, kInk, 1);
        DrawText(img_, text, {p.x - size.width / 2, p.y + size.height + 6}, kInk, kTickTextScale);
      } else {
        const cv::Point p = At(x_lo_, v);
        cv::line(img_, p, {p.x + 5, p.y}, kInk, 1);
        DrawText(img_, text, {p.x - size.width - 5, p.y + size.height / 2}, kInk, kTickTextScale);
      }
    }
  };
  draw(true);
  draw(false);
  DrawText(img_, x_name,
           {area_.x + area_.width - TextWidth(x_name, kTextScale), area_.y + area_.height + 40});
  DrawText(img_, y_name, {area_.x + 4, area_.y - 8});
}

void Chart::Polyline(const std::vector<cv::Point2d>& points, const cv::Scalar& colour,
                     int thickness) const {
  for (std::size_t i = 1; i < points.size(); ++i) {
    cv::line(img_, At(points[i - 1].x, points[i - 1].y), At(points[i].x, points[i].y), colour,
             thickness, cv::LINE_AA);
  }
}

void Chart::HorizontalLine(double y, const cv::Scalar& colour, const std::string& label) const {
  const cv::Point a = At(x_lo_, y), b = At(x_hi_, y);
  cv::line(img_, a, b, colour, 1, cv::LINE_8);
  DrawText(img_, label, {b.x - TextWidth(label, kTickTextScale) - 4, b.y - 5}, colour,
           kTickTextScale);
}

}  // namespace fp
