#include "fp/matching/match_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fp/common/json_writer.h"
#include "fp/common/text_format.h"

namespace fp {
namespace {

std::string NameOf(const Fingerprint& f, std::size_t index) {
  return f.id.empty() ? "#" + std::to_string(index + 1) : f.id;
}

std::size_t Shown(std::size_t n, std::size_t top) {
  return top == 0 ? n : std::min(n, top);
}

}  // namespace

std::string RankingName(const QueryRanking& ranking) {
  return ranking.name.empty() ? std::string(MatcherName(ranking.matcher)) : ranking.name;
}

std::vector<QueryRanking> MatchAll(const std::vector<Fingerprint>& references,
                                   const std::vector<Fingerprint>& queries,
                                   const std::vector<MatcherKind>& kinds,
                                   const CostOptions& options) {
  std::vector<QueryRanking> out;
  for (MatcherKind kind : kinds) {
    const auto matcher = MakeMatcher(kind, options);
    for (std::size_t q = 0; q < queries.size(); ++q) {
      QueryRanking ranking;
      ranking.query = q;
      ranking.matcher = kind;
      ranking.ranked =
          RankReferences(*matcher, references, queries[q], options.probability_temperature);
      out.push_back(std::move(ranking));
    }
  }
  return out;
}

std::string FingerprintSources::Where(std::size_t index) const {
  if (file.empty() || index >= lines.size()) return "";
  return file + ":" + std::to_string(lines[index]);
}

std::string FormatMatchText(const std::vector<Fingerprint>& references,
                            const std::vector<Fingerprint>& queries,
                            const std::vector<QueryRanking>& rankings, std::size_t top,
                            const FingerprintSources& reference_sources,
                            const FingerprintSources& query_sources) {
  // p is exp(-cost / tau) normalised over the references given: it ranks them, and a query
  // whose place is none of them still gives its best reference most of it.
  std::string out =
      "p: a relative score, exp(-cost / tau) normalised over these references (tau = [matching] "
      "probability_temperature): it compares the references, it is not the probability that "
      "the query's place is among them\n";
  char line[512];
  for (const QueryRanking& r : rankings) {
    const Fingerprint& q = queries[r.query];
    const std::string q_where = query_sources.Where(r.query);
    // Printf: ids, labels and paths of any length.
    out += Printf("query %s%s%s (%zu features%s%s), %s:\n", NameOf(q, r.query).c_str(),
                  q.label.empty() ? "" : " label ", q.label.c_str(), q.size(),
                  q_where.empty() ? "" : ", ", q_where.c_str(), RankingName(r).c_str());
    // The columns as wide as their widest entry in this block, so that long labels keep them
    // aligned.
    const std::size_t shown = Shown(r.ranked.size(), top);
    std::size_t label_w = 5, id_w = 2, where_w = 0;
    for (std::size_t i = 0; i < shown; ++i) {
      const std::size_t k = r.ranked[i].index;
      label_w = std::max(label_w, references[k].label.empty() ? 1 : references[k].label.size());
      id_w = std::max(id_w, NameOf(references[k], k).size());
      where_w = std::max(where_w, reference_sources.Where(k).size());
    }
    if (where_w > 0) where_w = std::max<std::size_t>(where_w, 9);
    const auto cell = [](const std::string& text, std::size_t width) {
      return text + std::string(width > text.size() ? width - text.size() : 0, ' ') + "  ";
    };
    out += "  rank  " + cell("label", label_w) + cell("id", id_w) +
           (where_w ? cell("file:line", where_w) : "") + "      cost       p  heading (deg)\n";
    for (std::size_t i = 0; i < shown; ++i) {
      const RankedReference& rr = r.ranked[i];
      const Fingerprint& ref = references[rr.index];
      std::snprintf(line, sizeof(line), "  %4zu  ", i + 1);
      out += line;
      out += cell(ref.label.empty() ? "-" : ref.label, label_w) +
             cell(NameOf(ref, rr.index), id_w) +
             (where_w ? cell(reference_sources.Where(rr.index), where_w) : "");
      std::snprintf(line, sizeof(line), "%10.4f  %6.4f  %13.1f\n", rr.match.cost, rr.probability,
                    rr.match.heading * 180.0 / M_PI);
      out += line;
    }
  }
  return out;
}

std::string FormatMatchJson(const std::vector<Fingerprint>& references,
                            const std::vector<Fingerprint>& queries,
                            const std::vector<QueryRanking>& rankings, std::size_t top,
                            const FingerprintSources& reference_sources,
                            const FingerprintSources& query_sources) {
  JsonWriter w;
  // The file and line of fingerprint `index` of a list, when known (keys added to the schema).
  const auto source = [&w](const FingerprintSources& sources, std::size_t index) {
    if (sources.file.empty() || index >= sources.lines.size()) return;
    w.Key("file").String(sources.file);
    w.Key("line").Integer(static_cast<long long>(sources.lines[index]));
  };
  w.BeginObject();
  w.Key("references").Integer(static_cast<long long>(references.size()));
  w.Key("queries").Integer(static_cast<long long>(queries.size()));
  w.Key("rankings").BeginArray();
  for (const QueryRanking& r : rankings) {
    const Fingerprint& q = queries[r.query];
    w.BeginObject();
    w.Key("query").String(NameOf(q, r.query));
    w.Key("label").String(q.label);
    w.Key("matcher").String(RankingName(r));
    source(query_sources, r.query);
    w.Key("ranked").BeginArray();
    for (std::size_t i = 0; i < Shown(r.ranked.size(), top); ++i) {
      const RankedReference& rr = r.ranked[i];
      const Fingerprint& ref = references[rr.index];
      w.BeginObject();
      w.Key("reference").String(NameOf(ref, rr.index));
      w.Key("label").String(ref.label);
      w.Key("cost").Number(rr.match.cost);
      w.Key("likelihood").Number(rr.likelihood);
      w.Key("probability").Number(rr.probability);
      w.Key("heading_rad").Number(rr.match.heading);
      w.Key("rotation").Integer(rr.match.rotation);
      source(reference_sources, rr.index);
      w.EndObject();
    }
    w.EndArray();
    w.EndObject();
  }
  w.EndArray();
  w.EndObject();
  return w.str();
}

}  // namespace fp
