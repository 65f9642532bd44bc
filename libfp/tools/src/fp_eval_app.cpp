// fp-eval: the paper's Table 1 protocol (§6) on labelled fingerprints — right classifications
// and mean rank per matcher, with recall@k, confusion matrices, heading errors and the fitted
// cost → probability temperature, and the peer baselines in the same harness, headed by the row to
// trust (recommended_recogniser.h).
#include <mrpt/config/CConfigFile.h>

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <utility>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/evaluation/baseline_rows.h"
#include "fp/evaluation/rankers.h"
#include "fp/evaluation/recognition_protocol.h"
#include "fp/evaluation/recognition_report.h"
#include "fp/evaluation/recognition_sets.h"
#include "fp/evaluation/recommended_recogniser.h"
#include "fp/matching/heading_window.h"
#include "fp/pipeline/config.h"
#include "fp/tools/apps.h"
#include "fp/tools/input_kind.h"

namespace fp {
namespace {

class FpEvalApp : public App {
 public:
  FpEvalApp()
      : App("fp-eval",
            "fp-eval: place recognition as in the paper's Table 1. Either --references REFS.fp "
            "--queries QUERIES.fp, or -i LABELLED.fp with --protocol first-per-label (the "
            "default: the first fingerprint of each label is "
            "its reference, the others are queries; adding --queries OTHER.fp takes the queries "
            "from OTHER.fp instead, its fingerprints that are not the first of their label, e.g. "
            "the same places in a changed world) or --protocol leave-one-out (every fingerprint "
            "whose label has two or more is a query against all the others; single places are "
            "distractors only)."),
        input_("i", "input", "Labelled fingerprints (.fp)", false, "", "LABELLED.fp", cmd()),
        refs_("r", "references", "Reference fingerprints (.fp)", false, "", "REFS.fp", cmd()),
        queries_("q", "queries", "Query fingerprints (.fp)", false, "", "QUERIES.fp", cmd()),
        protocol_("p", "protocol",
                  "How -i's labelled fingerprints split: first-per-label (default) or "
                  "leave-one-out",
                  false, "", "NAME", cmd()),
        matchers_("m", "matchers",
                  "all, or a comma list of min_energy, global_alignment, "
                  "global_alignment_uncertainty",
                  false, "all", "LIST", cmd()),
        config_("c", "config", "INI config ([matching] section)", false, "", "CONFIG.ini", cmd()),
        json_("", "json", "Also write the report as JSON to FILE", false, "", "FILE", cmd()),
        descriptors_("", "descriptors",
                     "Peer baselines: descriptors (.desc, fp-extract --descriptors) of -i's or "
                     "--references' fingerprints",
                     false, "", "FILE.desc", cmd()),
        query_descriptors_("", "query-descriptors",
                           "Descriptors of --queries' fingerprints (default: --descriptors)", false,
                           "", "FILE.desc", cmd()),
        heading_window_("", "heading-window",
                        "The robot's heading is known to within +-DEG (from the fingerprints' "
                        "poses; the paper's Table 1): the matchers only take rotations whose "
                        "alignment's heading lies within it or that read the query from "
                        "that heading on (default: unknown, all rotations)",
                        false, -1.0, "DEG", cmd()),
        colour_weight_("", "colour-weight",
                       "With --descriptors and a camera: the row "
                       "global_alignment_uncertainty_colour, the recommended recogniser, that "
                       "matcher's costs fused with the colour histogram's (each divided by its "
                       "median over the references) at this weight of colour, in [0, 1]; 0: no "
                       "such row (default: [matching] colour_weight of -c, which fp-calibrate "
                       "--images fits on labelled photos; 0.3 unfitted)",
                       false, 0.0, "W", cmd()),
        per_query_("", "per-query",
                   "Also print the recommended row query by query (its id, its label, the top "
                   "label, the rank), and give every row's in the JSON",
                   cmd()) {
    SetExample("fp-eval -i out/places.fp --descriptors out/places.desc");
    RetireLetter('d', "the descriptors are --descriptors (-d is topo-slam's output folder)");
  }

  void Run() override {
    if (json_.isSet()) RequirePath("--json", json_.getValue());
    RefuseSameFiles(
        {{"--input", input_.getValue(), ""},
         {"--references", refs_.getValue() == kFirstPerLabel ? "" : refs_.getValue(), ""},
         {"--queries", queries_.getValue(), ""},
         {"--config", config_.getValue(), ""},
         {"--descriptors", descriptors_.getValue(), ""},
         {"--query-descriptors", query_descriptors_.getValue(), ""}},
        {{"--json", json_.getValue(), ""}});
    // Each input is what its option reads, told by its first bytes (input_kind.h).
    RequireInputKind("--input", input_.getValue(), {FileKind::kFingerprints}, "a fingerprint file");
    if (refs_.getValue() != kFirstPerLabel) {
      RequireInputKind("--references", refs_.getValue(), {FileKind::kFingerprints},
                       "a fingerprint file");
    }
    RequireInputKind("--queries", queries_.getValue(), {FileKind::kFingerprints},
                     "a fingerprint file");
    RequireInputKind("--config", config_.getValue(), {FileKind::kIni}, "an INI config");
    RequireInputKind("--descriptors", descriptors_.getValue(), {FileKind::kDescriptors},
                     "a descriptor file");
    RequireInputKind("--query-descriptors", query_descriptors_.getValue(), {FileKind::kDescriptors},
                     "a descriptor file");
    if (!json_.getValue().empty()) CheckWritable(json_.getValue());  // before the evaluation
    std::optional<double> heading_window, heading_window_deg;
    if (heading_window_.isSet()) {
      heading_window = HeadingWindowRadians("--heading-window", heading_window_.getValue());
      heading_window_deg = heading_window_.getValue();
    }
    if (colour_weight_.isSet() &&
        !(colour_weight_.getValue() >= 0.0 && colour_weight_.getValue() <= 1.0)) {
      char text[64];
      std::snprintf(text, sizeof(text), "%g", colour_weight_.getValue());
      throw UsageError(std::string("--colour-weight ") + text + ": must be between 0 and 1");
    }
    const Config cfg = LoadConfig(config_.getValue());
    const double colour_weight =
        colour_weight_.isSet() ? colour_weight_.getValue() : cfg.matching.colour_weight;
    const auto kinds = ParseMatcherList(matchers_.getValue(), "--matchers");
    const RecognitionSets sets = ReadRecognitionSets(protocol_.getValue(), input_.getValue(),
                                                     refs_.getValue(), queries_.getValue());
    if (heading_window) {
      // The known heading comes from the poses: one error naming the file of a fingerprint
      // without one.
      const bool refs_from_file = !refs_.getValue().empty() && refs_.getValue() != kFirstPerLabel;
      const std::string& refs_file = refs_from_file ? refs_.getValue() : input_.getValue();
      const std::string& queries_file =
          queries_.getValue().empty() ? input_.getValue() : queries_.getValue();
      for (const auto& [set, file] :
           {std::pair{&sets.references, &refs_file}, std::pair{&sets.queries, &queries_file}}) {
        for (const Fingerprint& f : *set) {
          if (!f.pose) {
            throw Error(*file + ": fingerprint '" + f.id +
                        "' has no pose; --heading-window takes the heading from the poses");
          }
          if (f.size() > kMaxHeadingWindowFeatures) {
            throw Error(*file + ": fingerprint '" + f.id + "' has " + std::to_string(f.size()) +
                        " features; --heading-window matches at most " +
                        std::to_string(kMaxHeadingWindowFeatures) +
                        " (each rotation's alignment is traced: the work grows as the cube)");
          }
        }
      }
    }
    const std::string& query_descriptors = query_descriptors_.getValue().empty()
                                               ? descriptors_.getValue()
                                               : query_descriptors_.getValue();
    std::vector<RecognitionResult> results;
    bool fused_run = false;
    for (MatcherKind kind : kinds) {
      const auto matcher = MakeMatcher(kind, cfg.matching);
      const Ranker ranker =
          Memoised(MatcherRanker(*matcher, sets.references, sets.queries, heading_window));
      results.push_back(EvaluateRecognition(std::string(MatcherName(kind)), sets, ranker));
      // The fingerprint with an order-free appearance term (docs/design.md "Fused with
      // colour"), on the scores just computed.
      if (kind == MatcherKind::kGlobalAlignmentWithUncertainty && colour_weight > 0.0 &&
          !descriptors_.getValue().empty()) {
        if (auto fused =
                EvaluateFusedWithColour(kFusedWithColour, sets, ranker, descriptors_.getValue(),
                                        query_descriptors, colour_weight)) {
          results.push_back(std::move(*fused));
          fused_run = true;
        }
      }
    }
    // The peer baselines, in the same harness, reported apart from the matchers.
    std::vector<RecognitionResult> baselines;
    if (!descriptors_.getValue().empty()) {
      baselines = EvaluateBaselines(sets, descriptors_.getValue(), query_descriptors);
    }
    // The row to trust heads the table (recommended_recogniser.h).
    const std::string recommended = RecommendedRecogniser(colour_weight, fused_run);
    std::vector<RecognitionResult> rows;
    for (const auto* set : {&results, &baselines}) {
      for (const RecognitionResult& r : *set) {
        rows.insert(r.name == recommended ? rows.begin() : rows.end(), r);
      }
    }
    const bool recommended_run = !rows.empty() && rows.front().name == recommended;
    std::cout << "protocol: " << sets.protocol << "\n"
              << sets.references.size() << " references"
              << (sets.held_out.empty() ? "" : " (each query's own entry held out)") << ", "
              << sets.queries.size() << " queries\n"
              << "recommended: " << recommended
              << RecommendationNote(colour_weight, fused_run, recommended_run) << "\n"
              << FormatRecognitionTable(rows);
    if (per_query_.getValue() && !rows.empty())
      std::cout << FormatPerQuery(rows.front(), sets.queries);
    if (!json_.getValue().empty()) {
      WriteFileAtomically(
          json_.getValue(),
          FormatRecognitionJson(
              results, baselines, sets.protocol, heading_window_deg,
              recommended_run ? std::optional<std::string>(recommended) : std::nullopt,
              per_query_.getValue() ? &sets.queries : nullptr));
    }
  }

 private:
  // Why that row is recommended, and where its colour weight came from.
  std::string RecommendationNote(double colour_weight, bool fused_run, bool recommended_run) {
    if (!recommended_run) return ", not run (see -m)";
    char weight[32];
    std::snprintf(weight, sizeof(weight), "%g", colour_weight);
    // A config that does not name the key leaves it at its unfitted default.
    const bool in_config =
        !config_.getValue().empty() && mrpt::config::CConfigFile(config_.getValue())
                                           .keyExists(CostOptions::kSection, "colour_weight");
    const std::string source =
        colour_weight_.isSet() ? "--colour-weight"
        : in_config
            ? "[matching] colour_weight of " + config_.getValue()
            : "[matching] colour_weight, unfitted: fp-calibrate --images fits it to your photos";
    if (fused_run) {
      return " (the fingerprint fused with the colour histogram, colour weight " +
             std::string(weight) + " from " + source + ")";
    }
    if (colour_weight == 0.0) {
      return " (colour weight 0 from " + source + ": the fingerprint alone)";
    }
    return " (the fingerprint alone: fusing it with the colour histogram needs --descriptors "
           "with a camera's)";
  }

  TCLAP::ValueArg<std::string> input_, refs_, queries_, protocol_, matchers_, config_, json_,
      descriptors_, query_descriptors_;
  TCLAP::ValueArg<double> heading_window_;
  TCLAP::ValueArg<double> colour_weight_;
  TCLAP::SwitchArg per_query_;
};

}  // namespace

std::unique_ptr<App> MakeFpEvalApp() {
  return std::make_unique<FpEvalApp>();
}

}  // namespace fp
