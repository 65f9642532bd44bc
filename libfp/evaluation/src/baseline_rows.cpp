#include "fp/evaluation/baseline_rows.h"

#include <mrpt/system/filesystem.h>

#include <algorithm>
#include <map>

#include "fp/common/error.h"
#include "fp/evaluation/bag_of_words.h"
#include "fp/evaluation/fourier_signature.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/evaluation/rankers.h"
#include "fp/evaluation/sift_descriptors.h"

namespace fp {
namespace {

// Histograms are compared bin by bin: every descriptor of a kind, of the references and of the
// queries, must have as many values as the first; else an error naming the file and the
// fingerprint (a descriptor file cut or written by another configuration).
void CheckSizes(const char* kind, const std::vector<std::vector<float>>& refs,
                const std::vector<Fingerprint>& ref_fps, const std::string& ref_file,
                const std::vector<std::vector<float>>& queries,
                const std::vector<Fingerprint>& query_fps, const std::string& query_file) {
  const std::vector<float>* first = nullptr;
  const std::string* first_id = nullptr;
  const std::string* first_file = nullptr;
  const auto check = [&](const std::vector<std::vector<float>>& ds,
                         const std::vector<Fingerprint>& fps, const std::string& file) {
    for (std::size_t i = 0; i < ds.size(); ++i) {
      if (ds[i].empty()) continue;
      if (!first) {
        first = &ds[i], first_id = &fps[i].id, first_file = &file;
        continue;
      }
      if (ds[i].size() == first->size()) continue;
      throw Error(file + ": the " + kind + " descriptor of fingerprint '" + fps[i].id + "' has " +
                  std::to_string(ds[i].size()) + " values, that of '" + *first_id + "' (" +
                  *first_file + ") " + std::to_string(first->size()));
    }
  };
  check(refs, ref_fps, ref_file);
  check(queries, query_fps, query_file);
}

}  // namespace

std::optional<RecognitionResult> EvaluateFusedWithColour(
    const std::string& name, const RecognitionSets& sets, const Ranker& matcher,
    const std::string& reference_descriptors, const std::string& query_descriptors, double weight) {
  const auto ref_desc = ReadDescriptorFile(reference_descriptors);
  const auto query_desc =
      query_descriptors == reference_descriptors ? ref_desc : ReadDescriptorFile(query_descriptors);
  const auto r =
      DescriptorsOf(ref_desc, sets.references, reference_descriptors, DescriptorKind::kColour);
  const auto q =
      DescriptorsOf(query_desc, sets.queries, query_descriptors, DescriptorKind::kColour);
  if (std::none_of(r.begin(), r.end(), [](const auto& v) { return !v.empty(); })) {
    return std::nullopt;
  }
  CheckSizes("colour", r, sets.references, reference_descriptors, q, sets.queries,
             query_descriptors);
  return EvaluateRecognition(name, sets,
                             FusedRanker(matcher, DescriptorRanker(r, q), weight, sets.held_out));
}

std::vector<RecognitionResult> EvaluateBaselines(const RecognitionSets& sets,
                                                 const std::string& reference_descriptors,
                                                 const std::string& query_descriptors) {
  const auto ref_desc = ReadDescriptorFile(reference_descriptors);
  const auto query_desc =
      query_descriptors == reference_descriptors ? ref_desc : ReadDescriptorFile(query_descriptors);
  std::vector<RecognitionResult> rows;
  for (const DescriptorKind kind :
       {DescriptorKind::kColour, DescriptorKind::kRange, DescriptorKind::kFourier}) {
    const auto r = DescriptorsOf(ref_desc, sets.references, reference_descriptors, kind);
    const auto q = DescriptorsOf(query_desc, sets.queries, query_descriptors, kind);
    const bool any = std::any_of(r.begin(), r.end(), [](const auto& v) { return !v.empty(); });
    if (!any) continue;  // that sensor was not used (or a file without that key)
    if (kind != DescriptorKind::kFourier) {
      CheckSizes(kind == DescriptorKind::kColour ? "colour" : "range", r, sets.references,
                 reference_descriptors, q, sets.queries, query_descriptors);
    }
    if (kind == DescriptorKind::kFourier) {
      rows.push_back(EvaluateRecognition("fourier_signature", sets, FourierSignatureRanker(r, q)));
    } else {
      rows.push_back(EvaluateRecognition(
          kind == DescriptorKind::kColour ? "colour_histogram" : "range_histogram", sets,
          DescriptorRanker(r, q)));
    }
  }
  // The bag of words, from the sidecar SIFT files (left out when there are none).
  const std::string ref_sift = SiftFileFor(reference_descriptors);
  const std::string query_sift = SiftFileFor(query_descriptors);
  if (mrpt::system::fileExists(ref_sift) && mrpt::system::fileExists(query_sift)) {
    const auto ref_by_id = ReadSiftFile(ref_sift);
    const auto query_by_id = query_sift == ref_sift ? ref_by_id : ReadSiftFile(query_sift);
    const auto of = [](const std::map<std::string, cv::Mat>& by_id,
                       const std::vector<Fingerprint>& fps) {
      std::vector<cv::Mat> out;
      for (const Fingerprint& f : fps) {
        const auto it = by_id.find(f.id);
        out.push_back(it == by_id.end() ? cv::Mat() : it->second);  // none: no camera
      }
      return out;
    };
    const auto r = of(ref_by_id, sets.references), q = of(query_by_id, sets.queries);
    if (std::any_of(r.begin(), r.end(), [](const cv::Mat& m) { return !m.empty(); })) {
      rows.push_back(
          EvaluateRecognition("bag_of_words", sets, BagOfWordsRanker(r, q, sets.held_out)));
    }
  }
  return rows;
}

}  // namespace fp
