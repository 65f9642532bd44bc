#include "fp/matching/match_report.h"

#include <cmath>
#include <cstdio>

#include "fp/common/json_writer.h"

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

std::string FormatMatchText(const std::vector<Fingerprint>& references,
                            const std::vector<Fingerprint>& queries,
                            const std::vector<QueryRanking>& rankings, std::size_t top) {
  std::string out;
  char line[512];
  for (const QueryRanking& r : rankings) {
    const Fingerprint& q = queries[r.query];
    std::snprintf(line, sizeof(line), "query %s%s%s (%zu features), %s:\n",
                  NameOf(q, r.query).c_str(), q.label.empty() ? "" : " label ", q.label.c_str(),
                  q.size(), RankingName(r).c_str());
    out += line;
    for (std::size_t i = 0; i < Shown(r.ranked.size(), top); ++i) {
      const RankedReference& rr = r.ranked[i];
      const Fingerprint& ref = references[rr.index];
      std::snprintf(line, sizeof(line),
                    "  %2zu. %-16s %-14s cost %8.4f  p %6.4f  heading %6.1f deg\n", i + 1,
                    NameOf(ref, rr.index).c_str(), ref.label.c_str(), rr.match.cost, rr.probability,
                    rr.match.heading * 180.0 / M_PI);
      out += line;
    }
  }
  return out;
}

std::string FormatMatchJson(const std::vector<Fingerprint>& references,
                            const std::vector<Fingerprint>& queries,
                            const std::vector<QueryRanking>& rankings, std::size_t top) {
  JsonWriter w;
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
