// fp-eval: the paper's Table 1 protocol (§6) on labelled fingerprints — right classifications
// and mean rank per matcher, with recall@k, confusion matrices, heading errors and the fitted
// cost → probability temperature. Thin: parse, load, call libfp, report.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <iostream>
#include <sstream>

#include "fp/atomic_file.h"
#include "fp/config.h"
#include "fp/error.h"
#include "fp/fingerprint_io.h"
#include "fp/place_recognition.h"

namespace {

std::vector<fp::MatcherKind> ParseMatchers(const std::string& list) {
  if (list == "all") return fp::AllMatcherKinds();
  std::vector<fp::MatcherKind> kinds;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    const auto kind = fp::ParseMatcherName(name);
    if (!kind) {
      throw fp::Error("--matchers: unknown matcher '" + name +
                      "' (use all, min_energy, global_alignment, global_alignment_uncertainty)");
    }
    kinds.push_back(*kind);
  }
  if (kinds.empty()) throw fp::Error("--matchers: empty list");
  return kinds;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    TCLAP::CmdLine cmd(
        "fp-eval: place recognition as in the paper's Table 1. Either --references REFS.fp "
        "--queries QUERIES.fp, or -i LABELLED.fp --references first-per-label (the first "
        "fingerprint of each label is its reference, the others are queries); adding "
        "--queries OTHER.fp to the latter takes the queries from OTHER.fp instead (its "
        "fingerprints that are not the first of their label), e.g. the same places in a "
        "changed world.",
        ' ', "0.1");
    TCLAP::ValueArg<std::string> input("i", "input", "Labelled fingerprints (.fp)", false, "",
                                       "LABELLED.fp", cmd);
    TCLAP::ValueArg<std::string> refs("r", "references",
                                      "Reference fingerprints (.fp), or first-per-label", true, "",
                                      "REFS.fp", cmd);
    TCLAP::ValueArg<std::string> queries("q", "queries", "Query fingerprints (.fp)", false, "",
                                         "QUERIES.fp", cmd);
    TCLAP::ValueArg<std::string> matchers(
        "m", "matchers",
        "all, or a comma list of min_energy, global_alignment, global_alignment_uncertainty", false,
        "all", "LIST", cmd);
    TCLAP::ValueArg<std::string> config("c", "config", "INI config ([matching] section)", false, "",
                                        "CONFIG.ini", cmd);
    TCLAP::ValueArg<std::string> json("", "json", "Also write the report as JSON to FILE", false,
                                      "", "FILE", cmd);
    cmd.parse(argc, argv);

    const fp::Config cfg = fp::LoadConfig(config.getValue());
    const auto kinds = ParseMatchers(matchers.getValue());
    std::vector<fp::Fingerprint> references, query_list;
    if (refs.getValue() == "first-per-label") {
      if (input.getValue().empty()) throw fp::Error("--references first-per-label needs -i FILE");
      if (!queries.getValue().empty())
        throw fp::Error("--queries cannot be used with first-per-label");
      fp::SplitFirstPerLabel(fp::ReadFingerprintFile(input.getValue()), &references, &query_list);
      if (references.empty()) throw fp::Error(input.getValue() + ": no labelled fingerprints");
    } else {
      if (!input.getValue().empty())
        throw fp::Error("-i is only used with --references first-per-label");
      if (queries.getValue().empty())
        throw fp::Error("--queries is required with a reference file");
      references = fp::ReadFingerprintFile(refs.getValue());
      query_list = fp::ReadFingerprintFile(queries.getValue());
      if (references.empty()) throw fp::Error(refs.getValue() + ": no fingerprints in the file");
    }
    if (query_list.empty()) throw fp::Error("no queries to evaluate");

    std::vector<fp::RecognitionResult> results;
    for (fp::MatcherKind kind : kinds) {
      const auto matcher = fp::MakeMatcher(kind, cfg.matching);
      results.push_back(
          fp::EvaluateRecognition(std::string(fp::MatcherName(kind)), references, query_list,
                                  fp::MatcherRanker(*matcher, references, query_list)));
    }
    std::cout << references.size() << " references, " << query_list.size() << " queries\n"
              << fp::FormatRecognitionTable(results);
    if (!json.getValue().empty()) {
      fp::WriteFileAtomically(json.getValue(), fp::FormatRecognitionJson(results, {}));
    }
    return 0;
  } catch (const TCLAP::ArgException& e) {
    std::cerr << "fp-eval: " << e.argId() << ": " << e.error() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fp-eval: " << e.what() << "\n";
  }
  return 1;
}
