// fp-match: ranks reference fingerprints for each query fingerprint with one or all of the
// three matchers of paper §4, or (the default with --descriptors) with the recommended recogniser,
// the matcher with uncertainty fused with the colour histogram (recommended_recogniser.h).
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/evaluation/recommended_recogniser.h"
#include "fp/matching/match_report.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/tools/apps.h"
#include "fp/tools/input_kind.h"

namespace fp {
namespace {

// The colour histograms of `fingerprints` from the descriptor file `file` (one error naming the
// file for a missing id); empty when the file has none (no camera).
std::vector<std::vector<float>> ColourOf(const std::string& file,
                                         const std::vector<Fingerprint>& fingerprints) {
  auto colour =
      DescriptorsOf(ReadDescriptorFile(file), fingerprints, file, DescriptorKind::kColour);
  if (std::none_of(colour.begin(), colour.end(), [](const auto& v) { return !v.empty(); })) {
    colour.clear();
  }
  return colour;
}

class FpMatchApp : public App {
 public:
  FpMatchApp()
      : App("fp-match",
            "fp-match: for each query fingerprint, the reference fingerprints ranked by matching "
            "cost (all cyclic rotations), each named by its label, id and file:line, with its "
            "relative score p (exp(-cost / tau) normalised over the references: not a "
            "calibrated probability) and heading. By default the "
            "recommended recogniser: with --descriptors, global_alignment_uncertainty fused with "
            "the colour histogram at [matching] colour_weight (fp-calibrate --images fits it on "
            "labelled photos); without, or at weight 0, global_alignment_uncertainty."),
        refs_("r", "references", "Reference fingerprint file (.fp)", true, "", "REFS.fp", cmd()),
        queries_("q", "queries", "Query fingerprint file (.fp)", true, "", "QUERIES.fp", cmd()),
        matcher_("m", "matchers",
                 "all, or a comma list of min_energy, global_alignment, "
                 "global_alignment_uncertainty, global_alignment_uncertainty_colour (needs "
                 "--descriptors); default: the recommended recogniser (its former name --matcher "
                 "works too)",
                 false, "", "LIST", cmd()),
        config_("c", "config", "INI config ([matching] section)", false, "", "CONFIG.ini", cmd()),
        top_("k", "top", "References shown per query (0 = all)", false, 5, "K", cmd()),
        json_("", "json", "Also write the report as JSON to FILE", false, "", "FILE", cmd()),
        descriptors_("", "descriptors",
                     "The references' descriptors (.desc, fp-extract --descriptors): their colour "
                     "histograms, for the recommended recogniser",
                     false, "", "REFS.desc", cmd()),
        query_descriptors_("", "query-descriptors",
                           "The queries' descriptors (default: --descriptors)", false, "",
                           "QUERIES.desc", cmd()) {
    SetExample("fp-match -r datasets/demo/references.fp -q datasets/demo/queries.fp -k 2");
    KeepOldName("matcher", "matchers");  // fp-eval's name for the same list
  }

  void Run() override {
    if (top_.getValue() < 0) {
      throw UsageError("-k " + std::to_string(top_.getValue()) + ": must be >= 0 (0 = all)");
    }
    if (query_descriptors_.isSet() && !descriptors_.isSet()) {
      throw UsageError("--query-descriptors: needs --descriptors (the references')");
    }
    if (json_.isSet()) RequirePath("--json", json_.getValue());
    RefuseSameFiles({{"--references", refs_.getValue(), ""},
                     {"--queries", queries_.getValue(), ""},
                     {"--config", config_.getValue(), ""},
                     {"--descriptors", descriptors_.getValue(), ""},
                     {"--query-descriptors", query_descriptors_.getValue(), ""}},
                    {{"--json", json_.getValue(), ""}});
    // Each input is what its option reads, told by its first bytes (input_kind.h).
    RequireInputKind("--references", refs_.getValue(), {FileKind::kFingerprints},
                     "a fingerprint file");
    RequireInputKind("--queries", queries_.getValue(), {FileKind::kFingerprints},
                     "a fingerprint file");
    RequireInputKind("--config", config_.getValue(), {FileKind::kIni}, "an INI config");
    RequireInputKind("--descriptors", descriptors_.getValue(), {FileKind::kDescriptors},
                     "a descriptor file");
    RequireInputKind("--query-descriptors", query_descriptors_.getValue(), {FileKind::kDescriptors},
                     "a descriptor file");
    if (!json_.getValue().empty()) CheckWritable(json_.getValue());
    const Config cfg = LoadConfig(config_.getValue());
    // The list without the fused recogniser's name, which the matchers' parser does not know.
    bool fused = false;
    std::string list;
    for (const std::string& name : Names(matcher_.getValue())) {
      if (name == kFusedWithColour) {
        fused = true;
        continue;
      }
      if (name != "all" && !ParseMatcherName(name)) {
        throw Error("--matchers: unknown matcher '" + name +
                    "' (use all, min_energy, global_alignment, global_alignment_uncertainty, " +
                    kFusedWithColour + ")");
      }
      list += (list.empty() ? "" : ",") + name;
    }
    std::vector<MatcherKind> kinds;
    if (!list.empty()) kinds = ParseMatcherList(list, "--matchers");
    FingerprintSources reference_sources{refs_.getValue(), {}};
    FingerprintSources query_sources{queries_.getValue(), {}};
    const auto references = ReadFingerprintFile(refs_.getValue(), &reference_sources.lines);
    const auto queries = ReadFingerprintFile(queries_.getValue(), &query_sources.lines);
    if (references.empty()) throw Error(refs_.getValue() + ": no fingerprints in the file");
    std::vector<std::vector<float>> reference_colour, query_colour;
    if (descriptors_.isSet()) {
      const std::string& qd =
          query_descriptors_.isSet() ? query_descriptors_.getValue() : descriptors_.getValue();
      reference_colour = ColourOf(descriptors_.getValue(), references);
      query_colour = ColourOf(qd, queries);
      if (reference_colour.empty() != query_colour.empty()) {
        throw Error((reference_colour.empty() ? descriptors_.getValue() : qd) +
                    ": no colour histogram (no camera), where the other descriptors have one");
      }
    }
    const bool have_colour = !reference_colour.empty();
    if (matcher_.getValue().empty()) {  // the recommended recogniser
      fused = RecommendedRecogniser(cfg.matching.colour_weight, have_colour) == kFusedWithColour;
      if (!fused) {
        NoteWhyAlone(cfg.matching.colour_weight, references, queries);
        kinds.push_back(MatcherKind::kGlobalAlignmentWithUncertainty);
      }
    } else if (fused && !have_colour) {
      throw Error(std::string("--matchers ") + kFusedWithColour +
                  ": needs the colour histograms of a camera, --descriptors (fp-extract "
                  "--descriptors)");
    }
    auto rankings = MatchAll(references, queries, kinds, cfg.matching);
    if (fused) {
      for (QueryRanking& r :
           RankFusedWithColour(references, queries, reference_colour, query_colour, cfg.matching)) {
        rankings.push_back(std::move(r));
      }
    }
    std::cout << FormatMatchText(references, queries, rankings, top_.getValue(), reference_sources,
                                 query_sources);
    if (!json_.getValue().empty()) {
      WriteFileAtomically(json_.getValue(),
                          FormatMatchJson(references, queries, rankings, top_.getValue(),
                                          reference_sources, query_sources));
    }
  }

 private:
  // The comma list's names (none for an empty list); "all" stays one name.
  static std::vector<std::string> Names(const std::string& list) {
    std::vector<std::string> names;
    if (list.empty()) return names;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = list.find(',', start);
      names.push_back(list.substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos) return names;
      start = comma + 1;
    }
  }

  // Photos (the photos' profile makes rings) ranked by the fingerprint alone although a colour
  // weight is set: one line saying what the recommended recogniser needs.
  void NoteWhyAlone(double colour_weight, const std::vector<Fingerprint>& references,
                    const std::vector<Fingerprint>& queries) {
    const auto photo = [](const Fingerprint& f) { return HasRings(f); };
    if (colour_weight > 0.0 && !descriptors_.isSet() &&
        (std::any_of(references.begin(), references.end(), photo) ||
         std::any_of(queries.begin(), queries.end(), photo))) {
      std::cerr << "fp-match: photos ranked by global_alignment_uncertainty alone; the recommended "
                   "recogniser also weighs their colour histograms, given by --descriptors "
                   "(fp-extract --descriptors)\n";
    }
  }

  TCLAP::ValueArg<std::string> refs_, queries_, matcher_, config_;
  // int, not unsigned: TCLAP reads "-3" into an unsigned as 4294967293.
  TCLAP::ValueArg<int> top_;
  TCLAP::ValueArg<std::string> json_, descriptors_, query_descriptors_;
};

}  // namespace

std::unique_ptr<App> MakeFpMatchApp() {
  return std::make_unique<FpMatchApp>();
}

}  // namespace fp
