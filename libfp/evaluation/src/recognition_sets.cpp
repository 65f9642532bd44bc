#include "fp/evaluation/recognition_sets.h"

#include <map>

#include "fp/common/error.h"
#include "fp/model/fingerprint_io.h"

namespace fp {

void SplitFirstPerLabel(const std::vector<Fingerprint>& all, std::vector<Fingerprint>* refs,
                        std::vector<Fingerprint>* queries) {
  std::vector<std::string> labels;
  for (const Fingerprint& f : all) labels.push_back(f.label);
  const FirstPerLabelSplit split = SplitFirstPerLabel(labels);
  for (const std::size_t i : split.references) refs->push_back(all[i]);
  for (const std::size_t i : split.queries) queries->push_back(all[i]);
}

void SplitLeaveOneOut(const std::vector<Fingerprint>& all, std::vector<Fingerprint>* refs,
                      std::vector<Fingerprint>* queries, std::vector<int>* held_out) {
  std::map<std::string, int> count;
  for (const Fingerprint& f : all) {
    if (!f.label.empty()) ++count[f.label];
  }
  for (const Fingerprint& f : all) {
    if (f.label.empty()) continue;
    if (count[f.label] >= 2) {
      queries->push_back(f);
      held_out->push_back(static_cast<int>(refs->size()));
    }
    refs->push_back(f);
  }
}

RecognitionResult EvaluateRecognition(const std::string& name, const RecognitionSets& sets,
                                      const Ranker& ranker) {
  return EvaluateRecognition(name, sets.references, sets.queries, ranker, sets.held_out);
}

RecognitionSets ReadRecognitionSets(const std::string& protocol, const std::string& labelled,
                                    const std::string& references, const std::string& queries) {
  RecognitionSets sets;
  if (!protocol.empty() && protocol != kFirstPerLabel && protocol != kLeaveOneOut) {
    throw Error("--protocol: unknown protocol '" + protocol +
                "' (first-per-label or leave-one-out)");
  }
  if (protocol == kLeaveOneOut) {
    if (labelled.empty()) throw Error("--protocol leave-one-out needs -i LABELLED.fp");
    if (!references.empty()) throw Error("--references is not used with --protocol leave-one-out");
    if (!queries.empty()) throw Error("--queries is not used with --protocol leave-one-out");
    sets.protocol = kLeaveOneOut;
    SplitLeaveOneOut(ReadFingerprintFile(labelled), &sets.references, &sets.queries,
                     &sets.held_out);
    if (sets.references.empty()) throw Error(labelled + ": no labelled fingerprints");
    if (sets.queries.empty())
      throw Error(labelled + ": no label has two fingerprints, nothing to leave out");
    return sets;
  }
  if (references == kFirstPerLabel || (references.empty() && !labelled.empty())) {
    if (labelled.empty()) throw Error("--references first-per-label needs -i FILE");
    SplitFirstPerLabel(ReadFingerprintFile(labelled), &sets.references, &sets.queries);
    if (sets.references.empty()) throw Error(labelled + ": no labelled fingerprints");
    if (!queries.empty()) {
      // The same split of another file (e.g. the same places in a changed world): its
      // non-first fingerprints are the queries.
      std::vector<Fingerprint> unused;
      sets.queries.clear();
      SplitFirstPerLabel(ReadFingerprintFile(queries), &unused, &sets.queries);
    }
  } else {
    if (references.empty()) throw Error("either -i LABELLED.fp or --references REFS.fp is needed");
    if (!labelled.empty()) throw Error("-i is only used with --references first-per-label");
    if (!protocol.empty())
      throw Error("--protocol splits -i's file; it is not used with a reference file");
    sets.protocol = kGivenSets;
    if (queries.empty()) throw Error("--queries is required with a reference file");
    sets.references = ReadFingerprintFile(references);
    sets.queries = ReadFingerprintFile(queries);
    if (sets.references.empty()) throw Error(references + ": no fingerprints in the file");
  }
  if (sets.queries.empty()) throw Error("no queries to evaluate");
  return sets;
}

}  // namespace fp
