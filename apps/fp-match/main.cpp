// fp-match: ranks reference fingerprints for each query fingerprint with one or all of the
// three matchers of paper §4. Thin: parse, load, call libfp, report.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <iostream>
#include <sstream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/matching/match_report.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"

int main(int argc, char** argv) {
  try {
    TCLAP::CmdLine cmd(
        "fp-match: for each query fingerprint, the reference fingerprints ranked by matching "
        "cost (all cyclic rotations), with match probability and heading.",
        ' ', "0.1");
    TCLAP::ValueArg<std::string> refs("r", "references", "Reference fingerprint file (.fp)", true,
                                      "", "REFS.fp", cmd);
    TCLAP::ValueArg<std::string> queries("q", "queries", "Query fingerprint file (.fp)", true, "",
                                         "QUERIES.fp", cmd);
    TCLAP::ValueArg<std::string> matcher(
        "m", "matcher",
        "all, or a comma list of min_energy, global_alignment, global_alignment_uncertainty", false,
        "global_alignment_uncertainty", "LIST", cmd);
    TCLAP::ValueArg<std::string> config("c", "config", "INI config ([matching] section)", false, "",
                                        "CONFIG.ini", cmd);
    TCLAP::ValueArg<unsigned> top("k", "top", "References shown per query (0 = all)", false, 5, "K",
                                  cmd);
    TCLAP::ValueArg<std::string> json("", "json", "Also write the report as JSON to FILE", false,
                                      "", "FILE", cmd);
    cmd.parse(argc, argv);

    const fp::Config cfg = fp::LoadConfig(config.getValue());
    const auto kinds = fp::ParseMatcherList(matcher.getValue(), "--matcher");
    const auto references = fp::ReadFingerprintFile(refs.getValue());
    const auto query_list = fp::ReadFingerprintFile(queries.getValue());
    if (references.empty()) throw fp::Error(refs.getValue() + ": no fingerprints in the file");

    const auto rankings = fp::MatchAll(references, query_list, kinds, cfg.matching);
    std::cout << fp::FormatMatchText(references, query_list, rankings, top.getValue());
    if (!json.getValue().empty()) {
      fp::WriteFileAtomically(
          json.getValue(), fp::FormatMatchJson(references, query_list, rankings, top.getValue()));
    }
    return 0;
  } catch (const TCLAP::ArgException& e) {
    std::cerr << "fp-match: " << e.argId() << ": " << e.error() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fp-match: " << e.what() << "\n";
  }
  return 1;
}
