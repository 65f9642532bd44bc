#include "fp/report/calibration_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "fp/common/error.h"
#include "fp/common/json_writer.h"
#include "fp/report/chart.h"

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

void WriteScore(JsonWriter& w, const char* key, const RecognitionScore& s) {
  w.Key(key).BeginObject();
  w.Key("queries").Integer(s.queries);
  w.Key("mean_log_probability").Number(s.mean_log_probability);
  w.Key("top1").Number(s.top1);
  w.EndObject();
}

void WriteScore(JsonWriter& w, const char* key, const NewPlaceScore& s) {
  w.Key(key).BeginObject();
  w.Key("new_places").Integer(s.new_places);
  w.Key("revisits").Integer(s.revisits);
  w.Key("mean_log_probability").Number(s.mean_log_probability);
  w.Key("new_right").Number(s.new_right);
  w.Key("revisit_right").Number(s.revisit_right);
  w.EndObject();
}

void WriteParameters(JsonWriter& w, const char* key, const MatchingParameters& m) {
  w.Key(key).BeginObject();
  w.Key("occlusion_cost").Number(m.costs.occlusion_cost);
  w.Key("same_modality_cost").Number(m.costs.same_modality_cost);
  w.Key("appearance_cost").Number(m.costs.appearance_cost);
  w.Key("probability_temperature").Number(m.costs.probability_temperature);
  WriteBounds(w, "edge", m.uncertainty.edge);
  WriteBounds(w, "hue", m.uncertainty.hue);
  WriteBounds(w, "corner", m.uncertainty.corner);
  w.EndObject();
}

// "fit" and "held_out", each {"before", "after"}: a fit's scores on both parts of the drive.
template <class Score>
void WriteFitAndHeldOut(JsonWriter& w, const Score& fit_before, const Score& fit_after,
                        const Score& held_before, const Score& held_after) {
  w.Key("fit").BeginObject();
  WriteScore(w, "before", fit_before);
  WriteScore(w, "after", fit_after);
  w.EndObject();
  w.Key("held_out").BeginObject();
  WriteScore(w, "before", held_before);
  WriteScore(w, "after", held_after);
  w.EndObject();
}

void WriteRecognition(JsonWriter& w, const DiscriminativeResult& r) {
  w.Key("recognition").BeginObject();
  w.Key("fitted").Bool(r.fitted);
  w.Key("message").String(r.message);
  w.Key("places").Integer(r.places);
  w.Key("iterations").Integer(r.iterations);
  w.Key("best_iteration").Integer(r.best_iteration);
  WriteFitAndHeldOut(w, r.fit_before, r.fit_after, r.held_out_before, r.held_out_after);
  WriteParameters(w, "before", r.before);
  WriteParameters(w, "after", r.after);
  w.EndObject();
}

void WriteNewPlace(JsonWriter& w, const NewPlaceFit& r) {
  w.Key("new_place").BeginObject();
  w.Key("fitted").Bool(r.fitted);
  w.Key("message").String(r.message);
  w.Key("new_node_dissimilarity").BeginObject();
  w.Key("before").Number(r.before);
  w.Key("after").Number(r.after);
  w.EndObject();
  WriteFitAndHeldOut(w, r.fit_before, r.fit_after, r.held_out_before, r.held_out_after);
  w.EndObject();
}

void WriteMatcherChoice(JsonWriter& w, const std::vector<RecognitionCandidate>& candidates,
                        std::size_t kept) {
  w.Key("matcher").BeginObject();
  w.Key("kept").String(candidates.at(kept).name);
  w.Key("candidates").BeginArray();
  for (const RecognitionCandidate& c : candidates) {
    w.BeginObject();
    w.Key("name").String(c.name);
    w.Key("held_out").BeginObject();
    w.Key("queries").Integer(c.held_out.queries);
    w.Key("top1").Number(c.held_out.top1);
    w.Key("mean_log_probability").Number(c.held_out.mean_log_probability);
    w.EndObject();
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
}

}  // namespace

std::string FormatCalibrationJson(const std::vector<TypeCalibration>& types,
                                  const CalibrationInput& input,
                                  const DiscriminativeResult* recognition,
                                  const NewPlaceFit* new_place,
                                  const std::vector<RecognitionCandidate>* candidates,
                                  std::size_t kept) {
  JsonWriter w;
  w.BeginObject();
  w.Key("input").BeginObject();
  w.Key("experience").String(input.experience);
  w.Key("truth").String(input.truth);
  w.Key("association").String(input.association);
  w.Key("same_place_radius").Number(input.same_place_radius);
  w.Key("fingerprints").Integer(static_cast<long long>(input.fingerprints));
  w.Key("held_out_fraction").Number(input.held_out_fraction);
  if (input.heading_window_deg) {
    w.Key("heading_window_deg").Number(*input.heading_window_deg);
  } else {
    w.Key("heading_window_deg").Null();
  }
  w.Key("date").String(input.date);
  w.EndObject();
  double fit_before = 0, fit_after = 0, held_before = 0, held_after = 0;
  int fit_n = 0, held_n = 0;
  for (const auto& t : types) {
    fit_before += t.log_likelihood_before;
    fit_after += t.log_likelihood_after;
    fit_n += t.samples;
    held_before += t.held_out_log_likelihood_before;
    held_after += t.held_out_log_likelihood_after;
    held_n += t.held_out_samples;
  }
  w.Key("log_likelihood").BeginObject();
  w.Key("fit").BeginObject();
  w.Key("samples").Integer(fit_n);
  w.Key("before").Number(fit_before);
  w.Key("after").Number(fit_after);
  w.EndObject();
  w.Key("held_out").BeginObject();
  w.Key("samples").Integer(held_n);
  w.Key("before").Number(held_before);
  w.Key("after").Number(held_after);
  w.EndObject();
  w.EndObject();
  if (recognition) WriteRecognition(w, *recognition);
  if (new_place) WriteNewPlace(w, *new_place);
  if (candidates) WriteMatcherChoice(w, *candidates, kept);
  w.Key("types").BeginObject();
  for (const auto& t : types) {
    w.Key(TypeName(t.type)).BeginObject();
    w.Key("samples").Integer(t.samples);
    w.Key("reobserved").Integer(t.reobserved);
    w.Key("fitted").Bool(t.fitted);
    w.Key("message").String(t.message);
    w.Key("log_likelihood_before").Number(t.log_likelihood_before);
    w.Key("log_likelihood_after").Number(t.log_likelihood_after);
    w.Key("held_out_samples").Integer(t.held_out_samples);
    w.Key("held_out_log_likelihood_before").Number(t.held_out_log_likelihood_before);
    w.Key("held_out_log_likelihood_after").Number(t.held_out_log_likelihood_after);
    w.Key("value_min").Number(t.value_min);
    w.Key("value_max").Number(t.value_max);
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
    if (t.held_out_samples > 0) {
      std::snprintf(line, sizeof(line), "  held out: %d samples, log-likelihood %.2f -> %.2f\n",
                    t.held_out_samples, t.held_out_log_likelihood_before,
                    t.held_out_log_likelihood_after);
      out += line;
    }
    out += "  reliability after (predicted u bin: samples, mean predicted, observed rate):\n";
    for (const auto& b : t.reliability_after) {
      std::snprintf(line, sizeof(line), "    [%.2f, %.2f): %5d  %.3f  %.3f\n", b.u_low, b.u_high,
                    b.samples, b.mean_predicted, b.observed_rate);
      out += line;
    }
  }
  return out;
}

namespace {

// What a type's extraction value is, with its unit (uncertainty.h).
const char* ValueName(FeatureType type) {
  switch (type) {
    case FeatureType::kVerticalEdge:
      return "edge gradient (grey levels / pixel)";
    case FeatureType::kHue:
      return "hue patch mean saturation (0..1)";
    case FeatureType::kCorner:
    case FeatureType::kSegmentEnd:
      return "distance from the robot (m)";
    default:
      return "extraction value";
  }
}

}  // namespace

std::vector<PlottedFit> PlottedFits(const TypeCalibration& t, const CalibrationPlotFits& fits) {
  std::vector<PlottedFit> curves{{"base", t.before, false}};
  if (t.fitted) curves.push_back({"likelihood fit", t.after, false});
  if (fits.recognition) {
    const UncertaintyBounds* r = fits.recognition->BoundsFor(t.type);
    if (r && !(*r == t.before)) curves.push_back({"recognition fit", *r, false});
  }
  const UncertaintyBounds* written = fits.written ? fits.written->BoundsFor(t.type) : nullptr;
  for (PlottedFit& c : curves) c.written = written && *written == c.bounds;
  return curves;
}

std::string RenderCalibrationPng(const std::vector<TypeCalibration>& types,
                                 const std::vector<ReobservationSample>& samples,
                                 const CalibrationPlotFits& fits) {
  // One chart per type: u(value) of the base and of each fit over the data — the histogram of
  // the samples' values (grey bars, scaled to the tallest) and each bin's re-observed share
  // (green dots, larger with more samples).
  const int pw = 520, ph = 440, left = 64, right = 20, top = 50, bottom = 130;
  cv::Mat img(ph, pw * static_cast<int>(std::max<std::size_t>(types.size(), 1)), CV_8UC3,
              cv::Scalar(255, 255, 255));
  const cv::Scalar histogram_colour(200, 200, 200), observed_colour(0, 140, 0);
  const cv::Scalar base_colour(150, 150, 150), likelihood_colour(200, 60, 0);
  const cv::Scalar recognition_colour(0, 120, 230);
  for (std::size_t k = 0; k < types.size(); ++k) {
    const TypeCalibration& t = types[k];
    const int x0 = static_cast<int>(k) * pw;
    std::vector<const ReobservationSample*> mine;
    for (const auto& s : samples) {
      if (BoundsType(s.type) == t.type) mine.push_back(&s);
    }
    const std::vector<PlottedFit> curves = PlottedFits(t, fits);
    const auto colour_of = [&](const PlottedFit& c) {
      return c.name == "base"             ? base_colour
             : c.name == "likelihood fit" ? likelihood_colour
                                          : recognition_colour;
    };
    // The data's range (the fitted bounds may lie far outside it); the bounds without data.
    double lo = t.before.low_bound, hi = t.before.high_bound;
    for (const PlottedFit& c : curves) {
      lo = std::min(lo, c.bounds.low_bound), hi = std::max(hi, c.bounds.high_bound);
    }
    if (!mine.empty()) {
      lo = hi = mine.front()->value;
      for (const auto* s : mine) lo = std::min(lo, s->value), hi = std::max(hi, s->value);
    }
    const double span = hi - lo > 0 ? hi - lo : 1.0;
    const Chart chart(img, cv::Rect(x0 + left, top, pw - left - right, ph - top - bottom), lo,
                      lo + span, 0.0, 1.0);
    const int bins = 12;
    std::vector<int> n(bins, 0), hit(bins, 0);
    for (const auto* s : mine) {
      const int b = std::clamp(static_cast<int>((s->value - lo) / span * bins), 0, bins - 1);
      ++n[b];
      hit[b] += s->reobserved;
    }
    const int most = std::max(1, *std::max_element(n.begin(), n.end()));
    for (int b = 0; b < bins; ++b) {
      const double a = lo + b * span / bins, z = lo + (b + 1) * span / bins;
      cv::rectangle(img, chart.At(a, static_cast<double>(n[b]) / most), chart.At(z, 0.0),
                    histogram_colour, cv::FILLED);
    }
    chart.DrawAxes(ValueName(t.type), "u, re-observed share");
    for (int b = 0; b < bins; ++b) {
      if (n[b] == 0) continue;
      const double v = lo + (b + 0.5) * span / bins;
      const int r = 2 + static_cast<int>(std::min(8.0, std::sqrt(n[b]) / 3));
      cv::circle(img, chart.At(v, static_cast<double>(hit[b]) / n[b]), r, observed_colour,
                 cv::FILLED, cv::LINE_AA);
    }
    std::vector<LegendEntry> legend;
    for (const PlottedFit& c : curves) {
      std::vector<cv::Point2d> curve;
      for (int i = 0; i <= 100; ++i) {
        const double v = lo + span * i / 100.0;
        curve.emplace_back(v, c.bounds.Evaluate(v));
      }
      chart.Polyline(curve, colour_of(c), c.written ? 3 : 2);
      legend.push_back(
          {c.name + (c.written ? " (written)" : ""), colour_of(c), LegendEntry::Mark::kLine});
    }
    char title[128];
    std::snprintf(title, sizeof(title), "%s: %d samples%s", std::string(TypeName(t.type)).c_str(),
                  t.samples, t.fitted ? "" : " - likelihood not fitted");
    DrawTitle(img, title, {x0 + left, 24});
    legend.push_back({"re-observed share", observed_colour, LegendEntry::Mark::kDot});
    legend.push_back({"samples per bin (tallest = 1)", histogram_colour, LegendEntry::Mark::kBox});
    DrawLegend(img, cv::Rect(x0 + 10, ph - bottom + 52, pw - 20, bottom - 56), legend);
  }
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw Error("cannot encode PNG");
  return std::string(buf.begin(), buf.end());
}

namespace {

// One line on why τ moved, when it moved by more than half its value either way: what it is,
// what the fit maximises, and what in this experience pulled it that way.
std::string TauWhy(const DiscriminativeResult& r) {
  const double before = r.before.costs.probability_temperature;
  const double after = r.after.costs.probability_temperature;
  if (!(before > 0) || !(after > 0) || (after / before < 1.5 && before / after < 1.5)) return "";
  const char* pull = after < before
                         ? "a sharper P (a smaller tau) gains more on those than it loses on "
                           "the queries ranked wrong: tau fell"
                         : "a sharper P would lose more on the queries ranked wrong than it gains "
                           "on the others: tau rose";
  char line[512];
  std::snprintf(line, sizeof(line),
                "  why tau moved: P(place) is proportional to exp(-cost / tau), and the fit takes "
                "the tau of the highest mean log P(own place); the own place ranks first in "
                "%.1f %% of the fitted queries, so %s (tau alone never changes which ranks "
                "first)\n",
                100 * r.fit_after.top1, pull);
  return line;
}

}  // namespace

std::string FormatRecognitionText(const DiscriminativeResult& r) {
  std::string out = "recognition (discriminative fit): " + r.message + "\n";
  char line[256];
  const auto row = [&](const char* what, const RecognitionScore& b, const RecognitionScore& a) {
    std::snprintf(
        line, sizeof(line),
        "  %s: %d queries, mean log P(own place) %.3f -> %.3f, top-1 %.1f %% -> %.1f %%\n", what,
        a.queries, b.mean_log_probability, a.mean_log_probability, 100 * b.top1, 100 * a.top1);
    out += line;
  };
  row("fitted", r.fit_before, r.fit_after);
  row("held out", r.held_out_before, r.held_out_after);
  std::snprintf(line, sizeof(line),
                "  occlusion %.3g -> %.3g, same modality %.3g -> %.3g, appearance %.3g -> %.3g, "
                "tau %.3g -> %.3g\n",
                r.before.costs.occlusion_cost, r.after.costs.occlusion_cost,
                r.before.costs.same_modality_cost, r.after.costs.same_modality_cost,
                r.before.costs.appearance_cost, r.after.costs.appearance_cost,
                r.before.costs.probability_temperature, r.after.costs.probability_temperature);
  out += line;
  out += TauWhy(r);
  for (const auto& [name, b, a] :
       {std::tuple{"edge", r.before.uncertainty.edge, r.after.uncertainty.edge},
        std::tuple{"hue", r.before.uncertainty.hue, r.after.uncertainty.hue},
        std::tuple{"corner", r.before.uncertainty.corner, r.after.uncertainty.corner}}) {
    std::snprintf(line, sizeof(line),
                  "  %s: low %.4g high %.4g min %.3f  ->  low %.4g high %.4g min %.3f\n", name,
                  b.low_bound, b.high_bound, b.min_u, a.low_bound, a.high_bound, a.min_u);
    out += line;
  }
  return out;
}

std::string FormatMatcherChoiceText(const std::vector<RecognitionCandidate>& candidates,
                                    std::size_t kept) {
  std::string out = "matcher: the " + candidates.at(kept).name +
                    " (a fit is kept only when it recognises more held-out queries):\n";
  char line[160];
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const RecognitionScore& s = candidates[i].held_out;
    std::snprintf(line, sizeof(line), "  %c %-16s %d queries, top-1 %.1f %%, mean log P %.3f\n",
                  i == kept ? '*' : ' ', candidates[i].name.c_str(), s.queries, 100 * s.top1,
                  s.mean_log_probability);
    out += line;
  }
  return out;
}

std::string FormatNewPlaceText(const NewPlaceFit& r) {
  std::string out = "new place (likelihood of a place not in the map): " + r.message + "\n";
  char line[256];
  const auto row = [&](const char* what, const NewPlaceScore& b, const NewPlaceScore& a) {
    std::snprintf(line, sizeof(line),
                  "  %s: %d new places, %d revisits, mean log P(right) %.3f -> %.3f, new told "
                  "%.1f %% -> %.1f %%, revisits told %.1f %% -> %.1f %%\n",
                  what, a.new_places, a.revisits, b.mean_log_probability, a.mean_log_probability,
                  100 * b.new_right, 100 * a.new_right, 100 * b.revisit_right,
                  100 * a.revisit_right);
    out += line;
  };
  row("fitted", r.fit_before, r.fit_after);
  row("held out", r.held_out_before, r.held_out_after);
  std::snprintf(line, sizeof(line), "  new_node_dissimilarity %.4g -> %.4g\n", r.before, r.after);
  out += line;
  return out;
}

}  // namespace fp
