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

std::string FormatPerQuery(const RecognitionResult& row, const std::vector<Fingerprint>& queries) {
  // Columns as wide as their widest entry; a longer entry widens its line only.
  std::size_t id_width = 5, label_width = 5, top_width = 9;
  for (const Fingerprint& q : queries) {
    id_width = std::max(id_width, std::min<std::size_t>(q.id.size(), 40));
    label_width = std::max(label_width, std::min<std::size_t>(q.label.size(), 60));
  }
  for (const std::string& top : row.top_labels) {
    top_width = std::max(top_width, std::min<std::size_t>(top.size(), 60));
  }
  const auto pad = [](const std::string& text, std::size_t width) {
    return text + std::string(width > text.size() ? width - text.size() : 0, ' ');
  };
  std::string out = "per query, " + row.name + ":\n  " + pad("query", id_width) + "  " +
                    pad("label", label_width) + "  " + pad("top label", top_width) + "  rank\n";
  for (std::size_t q = 0; q < queries.size() && q < row.ranks.size(); ++q) {
    const std::string top =
        q < row.top_labels.size() && !row.top_labels[q].empty() ? row.top_labels[q] : "-";
    out += "  " + pad(queries[q].id, id_width) + "  " + pad(queries[q].label, label_width) + "  " +
           pad(top, top_width) + "  " + std::to_string(row.ranks[q]) + "\n";
  }
  return out;
}

namespace {
void WriteResult(JsonWriter& w, const RecognitionResult& r,
                 const std::vector<Fingerprint>* queries) {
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
  if (queries) {
    w.Key("per_query").BeginArray();
    for (std::size_t q = 0; q < queries->size() && q < r.ranks.size(); ++q) {
      w.BeginObject();
      w.Key("query").String((*queries)[q].id);
      w.Key("label").String((*queries)[q].label);
      if (q < r.top_labels.size() && !r.top_labels[q].empty()) {
        w.Key("top_label").String(r.top_labels[q]);
      } else {
        w.Key("top_label").Null();
      }
      w.Key("rank").Integer(r.ranks[q]);
      w.EndObject();
    }
    w.EndArray();
  }
  w.EndObject();
}
}  // namespace

std::string FormatRecognitionJson(const std::vector<RecognitionResult>& matchers,
                                  const std::vector<RecognitionResult>& baselines,
                                  const std::string& protocol,
                                  std::optional<double> heading_window_deg,
                                  std::optional<std::string> recommended,
                                  const std::vector<Fingerprint>* queries) {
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
  for (const auto& r : matchers) WriteResult(w, r, queries);
  w.EndObject();
  w.Key("baselines").BeginObject();
  for (const auto& r : baselines) WriteResult(w, r, queries);
  w.EndObject();
  if (recommended) {
    w.Key("recommended").String(*recommended);
  } else {
    w.Key("recommended").Null();
  }
  w.EndObject();
  return w.str();
}

}  // namespace fp
