// fp-eval: the paper's Table 1 protocol (§6) on labelled fingerprints — right classifications
// and mean rank per matcher, with recall@k, confusion matrices, heading errors and the fitted
// cost → probability temperature. Thin: parse, load, call libfp, report.
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <sstream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/evaluation/place_recognition.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"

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
    TCLAP::ValueArg<std::string> descriptors(
        "d", "descriptors",
        "Peer baselines: descriptors (.desc, fp-extract --descriptors) of -i's or --references' "
        "fingerprints",
        false, "", "FILE.desc", cmd);
    TCLAP::ValueArg<std::string> query_descriptors(
        "", "query-descriptors", "Descriptors of --queries' fingerprints (default: --descriptors)",
        false, "", "FILE.desc", cmd);
    cmd.parse(argc, argv);

    const fp::Config cfg = fp::LoadConfig(config.getValue());
    const auto kinds = fp::ParseMatcherList(matchers.getValue(), "--matchers");
    std::vector<fp::Fingerprint> references, query_list;
    if (refs.getValue() == "first-per-label") {
      if (input.getValue().empty()) throw fp::Error("--references first-per-label needs -i FILE");
      fp::SplitFirstPerLabel(fp::ReadFingerprintFile(input.getValue()), &references, &query_list);
      if (references.empty()) throw fp::Error(input.getValue() + ": no labelled fingerprints");
      if (!queries.getValue().empty()) {
        // The same split of another file (e.g. the same places in a changed world): its
        // non-first fingerprints are the queries.
        std::vector<fp::Fingerprint> unused;
        query_list.clear();
        fp::SplitFirstPerLabel(fp::ReadFingerprintFile(queries.getValue()), &unused, &query_list);
      }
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
    // The peer baselines, in the same harness, reported apart from the matchers.
    std::vector<fp::RecognitionResult> baselines;
    if (!descriptors.getValue().empty()) {
      const auto ref_desc = fp::ReadDescriptorFile(descriptors.getValue());
      const auto query_desc = query_descriptors.getValue().empty()
                                  ? ref_desc
                                  : fp::ReadDescriptorFile(query_descriptors.getValue());
      const auto pick = [](const std::vector<fp::PlaceDescriptor>& all,
                           const std::vector<fp::Fingerprint>& fps, const std::string& file,
                           bool colour) {
        std::map<std::string, const fp::PlaceDescriptor*> by_id;
        for (const auto& d : all) by_id[d.id] = &d;
        std::vector<std::vector<float>> out;
        for (const auto& f : fps) {
          const auto it = by_id.find(f.id);
          if (it == by_id.end())
            throw fp::Error(file + ": no descriptor for fingerprint id '" + f.id + "'");
          out.push_back(colour ? it->second->colour : it->second->range);
        }
        return out;
      };
      const std::string qfile = query_descriptors.getValue().empty() ? descriptors.getValue()
                                                                     : query_descriptors.getValue();
      for (bool colour : {true, false}) {
        const auto r = pick(ref_desc, references, descriptors.getValue(), colour);
        const auto q = pick(query_desc, query_list, qfile, colour);
        const bool any = std::any_of(r.begin(), r.end(), [](const auto& v) { return !v.empty(); });
        if (!any) continue;  // that sensor was not used
        baselines.push_back(fp::EvaluateRecognition(colour ? "colour_histogram" : "range_histogram",
                                                    references, query_list,
                                                    fp::DescriptorRanker(r, q)));
      }
    }
    std::vector<fp::RecognitionResult> rows = results;
    rows.insert(rows.end(), baselines.begin(), baselines.end());
    std::cout << references.size() << " references, " << query_list.size() << " queries\n"
              << fp::FormatRecognitionTable(rows);
    if (!json.getValue().empty()) {
      fp::WriteFileAtomically(json.getValue(), fp::FormatRecognitionJson(results, baselines));
    }
    return 0;
  } catch (const TCLAP::ArgException& e) {
    std::cerr << "fp-eval: " << e.argId() << ": " << e.error() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "fp-eval: " << e.what() << "\n";
  }
  return 1;
}
