// Which labelled fingerprints are references and which are queries (fp-eval --protocol):
//  - first-per-label (the paper's): the first fingerprint of each label is its reference, the
//    others are queries;
//  - leave-one-out: every fingerprint whose label has at least two is a query against ALL the
//    others (its own entry held out); a label with one fingerprint is a distractor only
//    (reference, never query). Every same-place pair is then tried both ways, and the labels
//    of single places compete with the right one as in first-per-label;
//  - given: a reference file and a query file.
#pragma once

#include <string>
#include <vector>

#include "fp/evaluation/recognition_protocol.h"
#include "fp/model/fingerprint.h"

namespace fp {

/// Splits labelled fingerprints: the first of each label becomes its reference, the rest
/// queries (file order). Unlabelled fingerprints are skipped.
void SplitFirstPerLabel(const std::vector<Fingerprint>& all, std::vector<Fingerprint>* references,
                        std::vector<Fingerprint>* queries);

/// Leave-one-out: every labelled fingerprint is a reference (file order); those whose label
/// has at least two fingerprints are also queries, and `held_out[q]` is the index of query q
/// among the references. Unlabelled fingerprints are skipped.
void SplitLeaveOneOut(const std::vector<Fingerprint>& all, std::vector<Fingerprint>* references,
                      std::vector<Fingerprint>* queries, std::vector<int>* held_out);

/// The protocol names of fp-eval --protocol.
inline constexpr const char* kFirstPerLabel = "first-per-label";
inline constexpr const char* kLeaveOneOut = "leave-one-out";
/// The protocol name of two separate files (--references REFS.fp --queries QUERIES.fp).
inline constexpr const char* kGivenSets = "given";

/// The references and queries of one evaluation, as fp-eval is told them.
struct RecognitionSets {
  std::string protocol = kFirstPerLabel;
  std::vector<Fingerprint> references;
  std::vector<Fingerprint> queries;
  std::vector<int> held_out;  ///< leave-one-out: query q is references[held_out[q]]; else empty
};
/// `protocol` empty or kFirstPerLabel, with `labelled` a labelled .fp file: its first
/// fingerprint of each label is the reference, the rest queries (a `queries` file, when given,
/// supplies the queries instead: its fingerprints that are not the first of their label);
/// `references` = "first-per-label" says the same. kLeaveOneOut with `labelled`: the
/// leave-one-out split of it (SplitLeaveOneOut; no `queries`). With `references` and `queries`
/// two .fp files (`labelled` and `protocol` empty) the protocol is kGivenSets. Throws fp::Error
/// naming the file or option on a wrong combination or protocol name, an empty reference set
/// or no queries.
RecognitionSets ReadRecognitionSets(const std::string& protocol, const std::string& labelled,
                                    const std::string& references, const std::string& queries);

/// EvaluateRecognition on the sets (their held-out references excluded per query).
RecognitionResult EvaluateRecognition(const std::string& name, const RecognitionSets& sets,
                                      const Ranker& ranker);

}  // namespace fp
