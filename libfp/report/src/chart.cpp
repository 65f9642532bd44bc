#include "fp/report/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace fp {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTickFontScale = 0.4;
const cv::Scalar kInk(0, 0, 0);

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

int DrawLegend(cv::Mat& img, cv::Point origin, const std::vector<LegendEntry>& entries) {
  int x = origin.x;
  for (const LegendEntry& e : entries) {
    const cv::Point mid{x + 9, origin.y - 4};
    switch (e.mark) {
      case LegendEntry::Mark::kLine:
        cv::line(img, {x, mid.y}, {x + 18, mid.y}, e.colour, 2, cv::LINE_AA);
        break;
      case LegendEntry::Mark::kDot:
        cv::circle(img, mid, 5, e.colour, cv::FILLED, cv::LINE_AA);
        break;
      case LegendEntry::Mark::kRing:
        cv::circle(img, mid, 6, e.colour, 2, cv::LINE_AA);
        break;
    }
    cv::putText(img, e.label, {x + 24, origin.y}, kFont, 0.45, kInk, 1, cv::LINE_8);
    int base = 0;
    x += 24 + cv::getTextSize(e.label, kFont, 0.45, 1, &base).width + 18;
  }
  return x;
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
      const cv::Size size = cv::getTextSize(text, kFont, kTickFontScale, 1, &base);
      if (horizontal) {
        const cv::Point p = At(v, y_lo_);
        cv::line(img_, p, {p.x, p.y - 5}, kInk, 1);
        cv::putText(img_, text, {p.x - size.width / 2, p.y + size.height + 5}, kFont,
                    kTickFontScale, kInk, 1, cv::LINE_8);
      } else {
        const cv::Point p = At(x_lo_, v);
        cv::line(img_, p, {p.x + 5, p.y}, kInk, 1);
        cv::putText(img_, text, {p.x - size.width - 4, p.y + size.height / 2}, kFont,
                    kTickFontScale, kInk, 1, cv::LINE_8);
      }
    }
  };
  draw(true);
  draw(false);
  int base = 0;
  const cv::Size xs = cv::getTextSize(x_name, kFont, 0.45, 1, &base);
  cv::putText(img_, x_name, {area_.x + area_.width - xs.width, area_.y + area_.height + 32}, kFont,
              0.45, kInk, 1, cv::LINE_8);
  cv::putText(img_, y_name, {area_.x + 4, area_.y - 6}, kFont, 0.45, kInk, 1, cv::LINE_8);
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
  int base = 0;
  const cv::Size size = cv::getTextSize(label, kFont, kTickFontScale, 1, &base);
  cv::putText(img_, label, {b.x - size.width - 4, b.y - 4}, kFont, kTickFontScale, colour, 1,
              cv::LINE_8);
}

}  // namespace fp
