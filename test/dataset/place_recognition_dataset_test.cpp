// Regression of fp-eval on real photos (label "dataset"): the real 360° photos of indoor
// places (docs/design.md, FP_SHARED_DIR), the fingerprints and the peer baselines' descriptors as
// fp-extract --images --descriptors writes them, scored as fp-eval scores them under both protocols
// (first-per-label and leave-one-out). Every matcher and baseline row must keep its measured
// figures (floors a little below them, docs/results.md "Place recognition on the
// real photos"); k-means is seeded, so the bag of words is
// deterministic. The same with each hall of one building a place of its own (revisits of one
// room), and with the photos' profile (apps/fp-extract/photos.ini, what fp-extract --images
// starts from). Skipped when the photos are not installed.
#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "fp/common/atomic_file.h"
#include "fp/evaluation/baseline_rows.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/evaluation/rankers.h"
#include "fp/evaluation/recognition_protocol.h"
#include "fp/evaluation/recognition_report.h"
#include "fp/evaluation/recognition_sets.h"
#include "fp/evaluation/recommended_recogniser.h"
#include "fp/evaluation/sift_descriptors.h"
#include "fp/matching/matcher.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/colour_weight_run.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"
#include "fp/test/source_dir.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

const std::string kPanoramas = std::string(FP_SHARED_DIR) + "/datasets/panoramas/labels.csv";
// The same photos labelled by room (each hall its own place): what a place recogniser is judged
// on (the dataset's README).
const std::string kRoomLabels = std::string(FP_SHARED_DIR) + "/datasets/panoramas/labels_rooms.csv";

struct Floor {
  double success_rate;  ///< at least
  double mean_rank;     ///< at most
};

// Measured at the robot camera's defaults (docs/results.md "Place recognition on the real photos";
// right %, mean rank), floored one query below (success) and 0.3 above (mean rank), so that a
// platform's rounding cannot fail CI:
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

// The shared photos' labels name a place per building where two are several halls of one
// building (brown_photostudio, christmas_photo_studio: different rooms, docs/design.md): the
// figures above count naming the building of another hall as right. A robot that takes another
// room for a place it knows has made a false merge, so the figures a user of the map needs are
// those of revisits of one room: the same photos with each of those halls a place of its own
// (a distractor), and only ferndale_studio (one studio, 8 photos) and studio_small (6) as the
// revisited rooms (docs/design.md "Same room, other rooms").
// Measured at the defaults: first-per-label (36 references, 12 queries) min_energy 50.00 2.75,
// global_alignment 41.67 2.42, with uncertainty 66.67 1.58, fused with colour 58.33 3.00,
// colour_histogram 33.33 19.50, fourier_signature 66.67 4.75, bag_of_words 83.33 2.00;
// leave-one-out (14 queries): 85.71 1.21, 71.43 1.36, 78.57 1.29, 71.43 2.43, 71.43 5.93,
// 100.00 1.00, 100.00 1.00. Floored one query below and 0.3 above, as above.
const std::map<std::string, std::map<std::string, Floor>> kSameRoomFloors = {
    {kFirstPerLabel,
     {{"min_energy", {0.41, 3.05}},
      {"global_alignment", {0.33, 2.72}},
      {"global_alignment_uncertainty", {0.58, 1.88}},
      {"global_alignment_uncertainty_colour", {0.5, 3.3}},
      {"colour_histogram", {0.25, 19.8}},
      {"fourier_signature", {0.58, 5.05}},
      {"bag_of_words", {0.75, 2.3}}}},
    {kLeaveOneOut,
     {{"min_energy", {0.78, 1.51}},
      {"global_alignment", {0.64, 1.66}},
      {"global_alignment_uncertainty", {0.71, 1.59}},
      {"global_alignment_uncertainty_colour", {0.64, 2.73}},
      {"colour_histogram", {0.64, 6.23}},
      {"fourier_signature", {0.92, 1.3}},
      {"bag_of_words", {0.92, 1.3}}}},
};

// The same with the photos' profile (apps/fp-extract/photos.ini, what fp-extract --images starts
// from: the edges' profile, the lower band as ring 1 and five band layers, whose pairs skip
// features at [matching] ringed_occlusion_cost), which changes the rows of the three matchers
// and the fused one (min energy through the rings: each ring is matched apart,
// ring_matcher.h). Measured (right %, mean rank; 2026-12-25, every band read from the photo
// shrunk once, vision_features.h), with the photos' labels: first-per-label min_energy 42.11
// 6.58, global_alignment 47.37 8.53, with uncertainty 57.89 7.74, fused 31.58 5.95;
// leave-one-out 56.52 2.39, 65.22 3.09, 73.91 2.61, 69.57 2.57; each hall a place:
// first-per-label 66.67 1.83, 75.00 1.67, 91.67 1.25, 50.00 4.25; leave-one-out 85.71 1.14,
// 92.86 1.07, 100.00 1.00, 78.57 2.86. The baselines' rows are those above (the profile does
// not touch the descriptors).
std::map<std::string, std::map<std::string, Floor>> WithPhotosProfile(
    std::map<std::string, std::map<std::string, Floor>> floors, bool per_room) {
  auto& fpl = floors.at(kFirstPerLabel);
  auto& loo = floors.at(kLeaveOneOut);
  if (!per_room) {
    fpl["min_energy"] = {0.36, 6.88};
    fpl["global_alignment"] = {0.42, 8.83};
    fpl["global_alignment_uncertainty"] = {0.52, 8.04};
    fpl["global_alignment_uncertainty_colour"] = {0.26, 6.25};
    loo["min_energy"] = {0.52, 2.69};
    loo["global_alignment"] = {0.60, 3.39};
    loo["global_alignment_uncertainty"] = {0.69, 2.91};
    loo["global_alignment_uncertainty_colour"] = {0.65, 2.87};
  } else {
    fpl["min_energy"] = {0.58, 2.13};
    fpl["global_alignment"] = {0.66, 1.97};
    fpl["global_alignment_uncertainty"] = {0.83, 1.55};
    fpl["global_alignment_uncertainty_colour"] = {0.41, 4.55};
    loo["min_energy"] = {0.78, 1.44};
    loo["global_alignment"] = {0.85, 1.37};
    loo["global_alignment_uncertainty"] = {0.92, 1.30};
    loo["global_alignment_uncertainty_colour"] = {0.71, 3.16};
  }
  return floors;
}

const std::set<std::string> kHallsOfOneBuilding = {"brown_photostudio", "christmas_photo_studio"};

// The photos' fingerprints and descriptors as fp-extract writes them with a config: the library's
// defaults, those of the robot's camera ("defaults": fp-extract --images -c
// apps/fp-extract/fp-extract.ini), or the photos' profile ("photos": fp-extract --images, as
// PhotosProfile in config.h). Extracted once per config for all the tests (decoding 48 photos
// and their SIFT takes seconds).
struct ExtractedPhotos {
  Config cfg;
  std::vector<Fingerprint> fingerprints;
  std::vector<PlaceDescriptor> descriptors;
};
const ExtractedPhotos& PhotosExtractedWith(const std::string& profile) {
  static std::map<std::string, ExtractedPhotos> cache;
  auto it = cache.find(profile);
  if (it == cache.end()) {
    ExtractedPhotos photos;
    if (profile == "photos") photos.cfg = PhotosProfile();
    ExtractionStats stats;
    photos.fingerprints =
        ExtractFromImageList(kPanoramas, photos.cfg, stats, {}, &photos.descriptors);
    it = cache.emplace(profile, std::move(photos)).first;
  }
  return it->second;
}

// Every row under both protocols, of the photos extracted with `profile` (with `per_room`, each
// photo of kHallsOfOneBuilding a place of its own), checked against `floors`.
void ExpectFloors(const std::string& profile, bool per_room,
                  const std::map<std::string, std::map<std::string, Floor>>& floors) {
  const ExtractedPhotos& photos = PhotosExtractedWith(profile);
  const Config& cfg = photos.cfg;
  auto fps = photos.fingerprints;
  int relabelled = 0;
  for (Fingerprint& f : fps) {
    if (per_room && kHallsOfOneBuilding.count(f.label) != 0) {
      f.label += "#" + f.id;
      ++relabelled;
    }
  }
  if (per_room) {
    ASSERT_EQ(relabelled, 9) << "the shared photos' halls (6 + 3) are each a place";
  }
  const std::string stem = profile + (per_room ? "_per_room" : "");
  const std::string fp_file = test::TempPath(stem + ".fp");
  const std::string desc_file = test::TempPath(stem + ".desc");
  WriteFingerprintFile(fp_file, fps);
  WriteFileAtomically(desc_file, FormatDescriptorFile(photos.descriptors));
  WriteSiftFile(SiftFileFor(desc_file), photos.descriptors);
  for (const std::string protocol : {kFirstPerLabel, kLeaveOneOut}) {
    const RecognitionSets sets = ReadRecognitionSets(protocol, fp_file, "", "");
    std::vector<RecognitionResult> rows;
    for (const MatcherKind kind : AllMatcherKinds()) {
      const auto matcher = MakeMatcher(kind, cfg.matching);
      const Ranker ranker = Memoised(MatcherRanker(*matcher, sets.references, sets.queries));
      rows.push_back(EvaluateRecognition(std::string(MatcherName(kind)), sets, ranker));
      if (kind == MatcherKind::kGlobalAlignmentWithUncertainty) {  // as fp-eval adds it
        auto fused =
            EvaluateFusedWithColour(std::string(MatcherName(kind)) + "_colour", sets, ranker,
                                    desc_file, desc_file, CostOptions().colour_weight);
        ASSERT_TRUE(fused.has_value()) << "the photos have colour descriptors";
        rows.push_back(std::move(*fused));
      }
    }
    for (auto& b : EvaluateBaselines(sets, desc_file, desc_file)) rows.push_back(std::move(b));
    std::printf("%s, protocol %s\n%s", stem.c_str(), protocol.c_str(),
                FormatRecognitionTable(rows).c_str());
    const auto& protocol_floors = floors.at(protocol);
    ASSERT_EQ(rows.size(), protocol_floors.size()) << protocol << ": a row is missing";
    for (const RecognitionResult& r : rows) {
      const Floor& f = protocol_floors.at(r.name);
      EXPECT_GE(r.success_rate, f.success_rate) << stem << " " << protocol << " " << r.name;
      EXPECT_LE(r.mean_rank, f.mean_rank) << stem << " " << protocol << " " << r.name;
    }
  }
}

TEST(PlaceRecognitionOnPhotos, EveryRowKeepsItsFiguresUnderBothProtocols) {
  if (!mrpt::system::fileExists(kPanoramas))
    GTEST_SKIP() << kPanoramas << " not available (the shared real photos, docs/design.md)";
  ExpectFloors("defaults", false, kFloors);
}

TEST(PlaceRecognitionOnPhotos, RevisitsOfOneRoomKeepTheirFiguresWithEachHallAPlace) {
  if (!mrpt::system::fileExists(kPanoramas))
    GTEST_SKIP() << kPanoramas << " not available (the shared real photos, docs/design.md)";
  ExpectFloors("defaults", true, kSameRoomFloors);
}

TEST(PlaceRecognitionOnPhotos, ThePhotosProfileKeepsItsFiguresWithBothLabellings) {
  if (!mrpt::system::fileExists(kPanoramas))
    GTEST_SKIP() << kPanoramas << " not available (the shared real photos, docs/design.md)";
  ASSERT_TRUE(PhotosExtractedWith("photos").cfg.camera.lower_band)
      << "the photos' profile has the lower band";
  ASSERT_EQ(PhotosExtractedWith("photos").cfg.camera.band_layers, 5)
      << "the photos' profile has five band layers";
  ExpectFloors("photos", false, WithPhotosProfile(kFloors, false));
  ExpectFloors("photos", true, WithPhotosProfile(kSameRoomFloors, true));
}

// The recommended recogniser on the room labels, as a user gets it: fp-calibrate --images fits
// the colour weight on the photos (each held out in turn), and fp-eval, given that config, heads
// its table with the recommended row. Under both protocols that row must be at least as good as
// every other row and baseline, and strictly better than every baseline first-per-label; and keep
// its figures: measured (right %, mean rank) first-per-label 91.67 1.25, leave-one-out 100.00
// 1.00 (the fit keeps colour weight 0 on these photos: the matcher with uncertainty alone),
// floored one query below and 0.3 above as above.
TEST(PlaceRecognitionOnPhotos, TheRecommendedRecogniserFittedOnRoomLabelsLeadsEveryRow) {
  if (!mrpt::system::fileExists(kRoomLabels))
    GTEST_SKIP() << kRoomLabels << " not available (the shared real photos, docs/design.md)";
  ColourWeightRunOptions o;
  o.images = kRoomLabels;
  const ColourWeightRunResult fit = RunColourWeightCalibration(o, [](const std::string&) {});
  std::printf("%s", fit.text.c_str());
  const std::string ini = test::TempPath("rooms_fit.ini");
  WriteFileAtomically(ini, fit.config);
  const Config cfg = LoadConfig(ini);
  ASSERT_EQ(cfg.matching.colour_weight, fit.fit.weight());
  ASSERT_TRUE(cfg.camera.lower_band) << "the fit's config is the photos' profile";
  ExtractionStats stats;
  std::vector<PlaceDescriptor> descriptors;
  const auto fps = ExtractFromImageList(kRoomLabels, cfg, stats, {}, &descriptors);
  const std::string fp_file = test::TempPath("rooms.fp");
  const std::string desc_file = test::TempPath("rooms.desc");
  WriteFingerprintFile(fp_file, fps);
  WriteFileAtomically(desc_file, FormatDescriptorFile(descriptors));
  WriteSiftFile(SiftFileFor(desc_file), descriptors);
  const std::map<std::string, Floor> floors = {{kFirstPerLabel, {0.83, 1.55}},
                                               {kLeaveOneOut, {0.92, 1.30}}};
  for (const std::string protocol : {kFirstPerLabel, kLeaveOneOut}) {
    const RecognitionSets sets = ReadRecognitionSets(protocol, fp_file, "", "");
    std::vector<RecognitionResult> rows;
    bool fused = false;
    for (const MatcherKind kind : AllMatcherKinds()) {
      const auto matcher = MakeMatcher(kind, cfg.matching);
      const Ranker ranker = Memoised(MatcherRanker(*matcher, sets.references, sets.queries));
      rows.push_back(EvaluateRecognition(std::string(MatcherName(kind)), sets, ranker));
      if (kind == MatcherKind::kGlobalAlignmentWithUncertainty && cfg.matching.colour_weight > 0) {
        auto row = EvaluateFusedWithColour(kFusedWithColour, sets, ranker, desc_file, desc_file,
                                           cfg.matching.colour_weight);
        ASSERT_TRUE(row.has_value()) << "the photos have colour descriptors";
        rows.push_back(std::move(*row));
        fused = true;
      }
    }
    const std::vector<RecognitionResult> baselines = EvaluateBaselines(sets, desc_file, desc_file);
    ASSERT_EQ(baselines.size(), 3u) << "colour histogram, Fourier signature, bag of words";
    rows.insert(rows.end(), baselines.begin(), baselines.end());
    std::printf("rooms, protocol %s\n%s", protocol.c_str(), FormatRecognitionTable(rows).c_str());
    const std::string recommended = RecommendedRecogniser(cfg.matching.colour_weight, fused);
    const auto it = std::find_if(rows.begin(), rows.end(),
                                 [&](const RecognitionResult& r) { return r.name == recommended; });
    ASSERT_NE(it, rows.end()) << recommended;
    for (const RecognitionResult& r : rows) {
      EXPECT_GE(it->success_rate, r.success_rate) << protocol << ": " << r.name;
    }
    for (const RecognitionResult& b : baselines) {
      if (protocol == kFirstPerLabel) {
        EXPECT_GT(it->success_rate, b.success_rate) << protocol << ": " << b.name;
      }
    }
    EXPECT_GE(it->success_rate, floors.at(protocol).success_rate) << protocol;
    EXPECT_LE(it->mean_rank, floors.at(protocol).mean_rank) << protocol;
  }
}

}  // namespace
}  // namespace fp
