#include "fp/calibration/calibration_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fp/common/error.h"
#include "fp/common/json_writer.h"

namespace fp {
namespace {

void WriteBounds(JsonWriter& w, const char* key, const UncertaintyBounds& b) {
  w.Key(key).BeginObject();
  w.Key("low_bound").Number(b.low_bound);
  w.Key("high_bound").Number(b.high_bound);
  w.Key("min").Number(b.min_u);
  w.Key("max").Number(b.max_u);
  w.EndObject();
}

void WriteReliability(JsonWriter& w, const char* key, const std::vector<ReliabilityBin>& bins) {
  w.Key(key).BeginArray();
  for (const auto& b : bins) {
    w.BeginObject();
    w.Key("u_low").Number(b.u_low);
    w.Key("u_high").Number(b.u_high);
    w.Key("samples").Integer(b.samples);
    w.Key("mean_predicted").Number(b.mean_predicted);
    w.Key("observed_rate").Number(b.observed_rate);
    w.EndObject();
  }
  w.EndArray();
}

}  // namespace

std::string FormatCalibrationJson(const std::vector<TypeCalibration>& types) {
  JsonWriter w;
  w.BeginObject();
  w.Key("types").BeginObject();
  for (const auto& t : types) {
    w.Key(TypeName(t.type)).BeginObject();
    w.Key("samples").Integer(t.samples);
    w.Key("reobserved").Integer(t.reobserved);
    w.Key("fitted").Bool(t.fitted);
    w.Key("message").String(t.message);
    w.Key("log_likelihood_before").Number(t.log_likelihood_before);
    w.Key("log_likelihood_after").Number(t.log_likelihood_after);
    WriteBounds(w, "before", t.before);
    WriteBounds(w, "after", t.after);
    WriteReliability(w, "reliability_before", t.reliability_before);
    WriteReliability(w, "reliability_after", t.reliability_after);
    w.EndObject();
  }
  w.EndObject();
  w.EndObject();
  return w.str();
}

std::string FormatCalibrationText(const std::vector<TypeCalibration>& types) {
  std::string out;
  char line[256];
  for (const auto& t : types) {
    std::snprintf(line, sizeof(line), "%s: %d samples, %d re-observed\n",
                  std::string(TypeName(t.type)).c_str(), t.samples, t.reobserved);
    out += line;
    out += "  " + t.message + "\n";
    std::snprintf(line, sizeof(line),
                  "  bounds low %.4g high %.4g min %.3f max %.3f  ->  low %.4g high %.4g min %.3f "
                  "max %.3f\n",
                  t.before.low_bound, t.before.high_bound, t.before.min_u, t.before.max_u,
                  t.after.low_bound, t.after.high_bound, t.after.min_u, t.after.max_u);
    out += line;
    std::snprintf(line, sizeof(line), "  log-likelihood %.2f -> %.2f\n", t.log_likelihood_before,
                  t.log_likelihood_after);
    out += line;
    out += "  reliability after (predicted u bin: samples, mean predicted, observed rate):\n";
    for (const auto& b : t.reliability_after) {
      std::snprintf(line, sizeof(line), "    [%.2f, %.2f): %5d  %.3f  %.3f\n", b.u_low, b.u_high,
                    b.samples, b.mean_predicted, b.observed_rate);
      out += line;
    }
  }
  return out;
}

std::string RenderCalibrationPng(const std::vector<TypeCalibration>& types,
                                 const std::vector<ReobservationSample>& samples) {
  const int pw = 420, ph = 320, m = 40;
  cv::Mat img(ph, pw * static_cast<int>(std::max<std::size_t>(types.size(), 1)), CV_8UC3,
              cv::Scalar(255, 255, 255));
  for (std::size_t k = 0; k < types.size(); ++k) {
    const TypeCalibration& t = types[k];
    const int x0 = static_cast<int>(k) * pw;
    std::vector<const ReobservationSample*> mine;
    for (const auto& s : samples) {
      const FeatureType st = s.type == FeatureType::kSegmentEnd ? FeatureType::kCorner : s.type;
      if (st == t.type) mine.push_back(&s);
    }
    // The data's range (the fitted bounds may lie far outside it); the bounds without data.
    double lo = std::min(t.before.low_bound, t.after.low_bound);
    double hi = std::max(t.before.high_bound, t.after.high_bound);
    if (!mine.empty()) {
      lo = hi = mine.front()->value;
      for (const auto* s : mine) lo = std::min(lo, s->value), hi = std::max(hi, s->value);
    }
    const double span = hi - lo > 0 ? hi - lo : 1.0;
    const auto px = [&](double v) {
      return x0 + m + static_cast<int>((v - lo) / span * (pw - 2 * m));
    };
    const auto py = [&](double u) { return ph - m - static_cast<int>(u * (ph - 2 * m)); };
    cv::rectangle(img, {px(lo), py(1.0)}, {px(hi), py(0.0)}, {0, 0, 0});
    // Binned observed rates.
    const int bins = 12;
    std::vector<int> n(bins, 0), hit(bins, 0);
    for (const auto* s : mine) {
      const int b = std::clamp(static_cast<int>((s->value - lo) / span * bins), 0, bins - 1);
      ++n[b];
      hit[b] += s->reobserved;
    }
    for (int b = 0; b < bins; ++b) {
      if (n[b] == 0) continue;
      const double v = lo + (b + 0.5) * span / bins;
      const int r = 2 + static_cast<int>(std::min(8.0, std::sqrt(n[b]) / 3));
      cv::circle(img, {px(v), py(static_cast<double>(hit[b]) / n[b])}, r, {0, 140, 0}, cv::FILLED);
    }
    for (int pass = 0; pass < 2; ++pass) {
      const UncertaintyBounds& bnd = pass == 0 ? t.before : t.after;
      const cv::Scalar colour = pass == 0 ? cv::Scalar(160, 160, 160) : cv::Scalar(200, 60, 0);
      cv::Point prev;
      for (int i = 0; i <= 100; ++i) {
        const double v = lo + span * i / 100.0;
        const cv::Point p{px(v), py(bnd.Evaluate(v))};
        if (i) cv::line(img, prev, p, colour, 2, cv::LINE_AA);
        prev = p;
      }
    }
    char title[128];
    std::snprintf(title, sizeof(title), "%s (%d samples)%s", std::string(TypeName(t.type)).c_str(),
                  t.samples, t.fitted ? "" : " - not fitted");
    cv::putText(img, title, {x0 + m, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0});
    std::snprintf(title, sizeof(title), "value %.3g .. %.3g", lo, hi);
    cv::putText(img, title, {x0 + m, ph - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0});
  }
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw Error("cannot encode PNG");
  return std::string(buf.begin(), buf.end());
}

}  // namespace fp
