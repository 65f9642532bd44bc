// fp-match: ranks reference fingerprints for each query fingerprint with one or all of the
// three matchers of paper §4.
#include <iostream>

#include "fp/common/atomic_file.h"
#include "fp/matching/match_report.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/tools/apps.h"

namespace fp {
namespace {

class FpMatchApp : public App {
 public:
  FpMatchApp()
      : App("fp-match",
            "fp-match: for each query fingerprint, the reference fingerprints ranked by matching "
            "cost (all cyclic rotations), with match probability and heading."),
        refs_("r", "references", "Reference fingerprint file (.fp)", true, "", "REFS.fp", cmd()),
        queries_("q", "queries", "Query fingerprint file (.fp)", true, "", "QUERIES.fp", cmd()),
        matcher_("m", "matchers",
                 "all, or a comma list of min_energy, global_alignment, "
                 "global_alignment_uncertainty (its former name --matcher works too)",
                 false, "global_alignment_uncertainty", "LIST", cmd()),
        config_("c", "config", "INI config ([matching] section)", false, "", "CONFIG.ini", cmd()),
        top_("k", "top", "References shown per query (0 = all)", false, 5, "K", cmd()),
        json_("", "json", "Also write the report as JSON to FILE", false, "", "FILE", cmd()) {
    KeepOldName("matcher", "matchers");  // fp-eval's name for the same list
  }

  void Run() override {
    if (top_.getValue() < 0) {
      throw UsageError("-k " + std::to_string(top_.getValue()) + ": must be >= 0 (0 = all)");
    }
    if (json_.isSet()) RequirePath("--json", json_.getValue());
    RefuseSameFiles({{"--references", refs_.getValue(), ""},
                     {"--queries", queries_.getValue(), ""},
                     {"--config", config_.getValue(), ""}},
                    {{"--json", json_.getValue(), ""}});
    if (!json_.getValue().empty()) CheckWritable(json_.getValue());
    const Config cfg = LoadConfig(config_.getValue());
    const auto kinds = ParseMatcherList(matcher_.getValue(), "--matchers");
    const auto references = ReadFingerprintFile(refs_.getValue());
    const auto queries = ReadFingerprintFile(queries_.getValue());
    if (references.empty()) throw Error(refs_.getValue() + ": no fingerprints in the file");
    const auto rankings = MatchAll(references, queries, kinds, cfg.matching);
    std::cout << FormatMatchText(references, queries, rankings, top_.getValue());
    if (!json_.getValue().empty()) {
      WriteFileAtomically(json_.getValue(),
                          FormatMatchJson(references, queries, rankings, top_.getValue()));
    }
  }

 private:
  TCLAP::ValueArg<std::string> refs_, queries_, matcher_, config_;
  // int, not unsigned: TCLAP reads "-3" into an unsigned as 4294967293.
  TCLAP::ValueArg<int> top_;
  TCLAP::ValueArg<std::string> json_;
};

}  // namespace

std::unique_ptr<App> MakeFpMatchApp() {
  return std::make_unique<FpMatchApp>();
}

}  // namespace fp
