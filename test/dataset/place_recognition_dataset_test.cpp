// Regression of fp-eval on real photos (label "dataset"): the real 360° photos of indoor
// places (docs/design.md, FP_SHARED_DIR), the fingerprints and the peer baselines' descriptors as
// fp-extract --images --descriptors writes them, scored as fp-eval scores them under both protocols
// (first-per-label and leave-one-out). Every matcher and baseline row must keep its measured
// figures (floors a little below them, README "fp-eval"); k-means is seeded, so the bag of words is
// deterministic. Skipped when the photos are not installed.
#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <cstdio>
#include <map>

#include "fp/common/atomic_file.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/evaluation/place_recognition.h"
#include "fp/evaluation/sift_descriptors.h"
#include "fp/matching/matcher.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

const std::string kPanoramas = std::string(FP_SHARED_DIR) + "/datasets/panoramas/labels.csv";

struct Floor {
  double success_rate;  ///< at least
  double mean_rank;     ///< at most
};

// Measured at the defaults (README "fp-eval"; right %, mean rank), floored one query below
// (success) and 0.3 above (mean rank), so that a platform's rounding cannot fail CI:
//  first-per-label: min_energy 31.58 5.95, global_alignment 31.58 5.63, with uncertainty
//    42.11 5.37, with uncertainty fused with colour 47.37 4.68, colour_histogram 31.58 12.74,
//    fourier_signature 42.11 6.05, bag_of_words 63.16 4.84;
//  leave-one-out: 52.17 3.48, 47.83 3.48, 52.17 3.57, 60.87 3.30, 60.87 4.30, 78.26 2.57,
//    73.91 2.48.
const std::map<std::string, std::map<std::string, Floor>> kFloors = {
    {kFirstPerLabel,
     {{"min_energy", {0.25, 6.25}},
      {"global_alignment", {0.25, 5.95}},
      {"global_alignment_uncertainty", {0.36, 5.7}},
      {"global_alignment_uncertainty_colour", {0.42, 4.98}},
      {"colour_histogram", {0.25, 13.05}},
      {"fourier_signature", {0.36, 6.35}},
      {"bag_of_words", {0.57, 5.15}}}},
    {kLeaveOneOut,
     {{"min_energy", {0.47, 3.8}},
      {"global_alignment", {0.43, 3.8}},
      {"global_alignment_uncertainty", {0.47, 3.9}},
      {"global_alignment_uncertainty_colour", {0.56, 3.6}},
      {"colour_histogram", {0.56, 4.6}},
      {"fourier_signature", {0.73, 2.9}},
      {"bag_of_words", {0.69, 2.8}}}},
};

TEST(PlaceRecognitionOnPhotos, EveryRowKeepsItsFiguresUnderBothProtocols) {
  if (!mrpt::system::fileExists(kPanoramas))
    GTEST_SKIP() << kPanoramas << " not available (the shared real photos, docs/design.md)";
  const Config cfg;
  ExtractionStats stats;
  std::vector<PlaceDescriptor> descriptors;
  const auto fps = ExtractFromImageList(kPanoramas, cfg, stats, {}, &descriptors);
  const std::string fp_file = test::TempPath("photos.fp");
  const std::string desc_file = test::TempPath("photos.desc");
  WriteFingerprintFile(fp_file, fps);
  WriteFileAtomically(desc_file, FormatDescriptorFile(descriptors));
  WriteSiftFile(SiftFileFor(desc_file), descriptors);
  for (const std::string protocol : {kFirstPerLabel, kLeaveOneOut}) {
    const RecognitionSets sets = ReadRecognitionSets(protocol, fp_file, "", "");
    std::vector<RecognitionResult> rows;
    for (const MatcherKind kind : AllMatcherKinds()) {
      const auto matcher = MakeMatcher(kind, cfg.matching);
      const Ranker ranker = Memoised(MatcherRanker(*matcher, sets.references, sets.queries));
      rows.push_back(EvaluateRecognition(std::string(MatcherName(kind)), sets, ranker));
      if (kind == MatcherKind::kGlobalAlignmentWithUncertainty) {  // as fp-eval adds it
        auto fused = EvaluateFusedWithColour(std::string(MatcherName(kind)) + "_colour", sets,
                                             ranker, desc_file, desc_file, kDefaultColourWeight);
        ASSERT_TRUE(fused.has_value()) << "the photos have colour descriptors";
        rows.push_back(std::move(*fused));
      }
    }
    for (auto& b : EvaluateBaselines(sets, desc_file, desc_file)) rows.push_back(std::move(b));
    std::printf("protocol %s\n%s", protocol.c_str(), FormatRecognitionTable(rows).c_str());
    const auto& floors = kFloors.at(protocol);
    ASSERT_EQ(rows.size(), floors.size()) << protocol << ": a row is missing";
    for (const RecognitionResult& r : rows) {
      const Floor& f = floors.at(r.name);
      EXPECT_GE(r.success_rate, f.success_rate) << protocol << " " << r.name;
      EXPECT_LE(r.mean_rank, f.mean_rank) << protocol << " " << r.name;
    }
  }
}

}  // namespace
}  // namespace fp
