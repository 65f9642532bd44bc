#include "fp/evaluation/recognition_report.h"

#include <algorithm>
#include <cstdio>

#include "fp/common/json_writer.h"

namespace fp {

std::string FormatRecognitionTable(const std::vector<RecognitionResult>& results) {
  std::string out;
  char line[256];
  // The name column: 30 wide, or as wide as the longest name (the columns stay aligned).
  int width = 30;
  for (const RecognitionResult& r : results) {
    width = std::max(width, static_cast<int>(std::min<std::size_t>(r.name.size(), 120)));
  }
  std::snprintf(line, sizeof(line), "%-*s %8s %10s %9s %9s %12s\n", width, "", "queries", "right %",
                "mean rank", "recall@3", "heading err");
  out += line;
  for (const RecognitionResult& r : results) {
    const double r3 =
        r.recall_at.empty() ? 0.0 : r.recall_at[std::min<std::size_t>(2, r.recall_at.size() - 1)];
    char heading[32] = "-";
    if (r.heading_samples > 0)
      std::snprintf(heading, sizeof(heading), "%.1f deg", r.heading_error_median_deg);
    std::snprintf(line, sizeof(line), "%-*s %8d %9.2f%% %9.2f %8.1f%% %12s\n", width,
                  r.name.c_str(), r.queries, 100.0 * r.success_rate, r.mean_rank, 100.0 * r3,
                  heading);
    out += line;
  }
  return out;
}

namespace {
void WriteResult(JsonWriter& w, const RecognitionResult& r) {
  w.Key(r.name).BeginObject();
  w.Key("success_rate").Number(r.success_rate);
  w.Key("mean_rank").Number(r.mean_rank);
  w.Key("right").Integer(r.right);
  w.Key("recall_at").BeginArray();
  for (double x : r.recall_at) w.Number(x);
  w.EndArray();
  w.Key("labels").BeginArray();
  for (const auto& l : r.labels) w.String(l);
  w.EndArray();
  w.Key("confusion").BeginArray();
  for (const auto& row : r.confusion) {
    w.BeginArray();
    for (int c : row) w.Integer(c);
    w.EndArray();
  }
  w.EndArray();
  w.Key("heading_samples").Integer(r.heading_samples);
  if (r.heading_samples > 0) {
    w.Key("heading_error_mean_deg").Number(r.heading_error_mean_deg);
    w.Key("heading_error_median_deg").Number(r.heading_error_median_deg);
  }
  if (r.fitted_temperature) w.Key("fitted_temperature").Number(*r.fitted_temperature);
  w.EndObject();
}
}  // namespace

std::string FormatRecognitionJson(const std::vector<RecognitionResult>& matchers,
                                  const std::vector<RecognitionResult>& baselines,
                                  const std::string& protocol,
                                  std::optional<double> heading_window_deg) {
  JsonWriter w;
  w.BeginObject();
  w.Key("protocol").String(protocol);
  if (heading_window_deg) {
    w.Key("heading_window_deg").Number(*heading_window_deg);
  } else {
    w.Key("heading_window_deg").Null();
  }
  const RecognitionResult* any =
      !matchers.empty() ? &matchers[0] : (!baselines.empty() ? &baselines[0] : nullptr);
  w.Key("queries").Integer(any ? any->queries : 0);
  w.Key("references").Integer(any ? any->references : 0);
  w.Key("matchers").BeginObject();
  for (const auto& r : matchers) WriteResult(w, r);
  w.EndObject();
  w.Key("baselines").BeginObject();
  for (const auto& r : baselines) WriteResult(w, r);
  w.EndObject();
  w.EndObject();
  return w.str();
}

}  // namespace fp
