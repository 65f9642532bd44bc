// The six tools (fp/tools/apps.h) on command lines: help, a run on the demo fingerprints, and
// errors that name the option or the file.
#include "fp/tools/apps.h"

#include <gtest/gtest.h>
#include <mrpt/system/filesystem.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/test/launch_app.h"
#include "fp/test/source_dir.h"
#include "fp/test/temp_paths.h"

namespace fp {
namespace {

using Outcome = test::LaunchOutcome;
using test::Launch;

TEST(Tools, TopoSlamHelpCreatesNothing) {
  const std::string dir = test::TempPath("help_out");
  testing::internal::CaptureStdout();
  const Outcome o = Launch(*MakeTopoSlamApp(), {"-i", "missing.rawlog", "-d", dir, "--help"});
  testing::internal::GetCapturedStdout();
  EXPECT_EQ(o.status, kExitOk);
  EXPECT_FALSE(mrpt::system::directoryExists(dir));
}

TEST(Tools, TopoSlamRefusesTheLowerBandBeforeMakingAnything) {
  const std::string dir = test::TempPath("lower_band_out");
  const Outcome o = Launch(*MakeTopoSlamApp(), {"-i", "missing.rawlog", "-d", dir, "-c",
                                                test::SourceDir() + "/apps/fp-extract/photos.ini"});
  EXPECT_EQ(o.status, kExitFailure);
  EXPECT_NE(o.err.find("lower_band = true: topo-slam does not support"), std::string::npos)
      << o.err;
  EXPECT_FALSE(mrpt::system::directoryExists(dir));
}

TEST(Tools, TopoSlamRefusesBandLayersBeforeMakingAnything) {
  const std::string dir = test::TempPath("band_layers_out");
  const std::string ini = test::TempPath("band_layers.ini");
  std::ofstream(ini) << "[camera]\nband_layers = 3\n";
  const Outcome o = Launch(*MakeTopoSlamApp(), {"-i", "missing.rawlog", "-d", dir, "-c", ini});
  EXPECT_EQ(o.status, kExitFailure);
  EXPECT_NE(o.err.find("band_layers = 3: topo-slam does not support"), std::string::npos) << o.err;
  EXPECT_FALSE(mrpt::system::directoryExists(dir));
}

// fp-extract --images starts from apps/fp-extract/photos.ini (PhotosProfile in config.h): the
// same file with or without it, and a -c key changes only itself (here: no lower band and one
// band layer, the edges' profile kept).
TEST(Tools, FpExtractImagesStartsFromThePhotosProfile) {
  const std::string dir = test::TempPath("photos_profile");
  mrpt::system::createDirectory(dir);
  // A dark post from floor to ceiling and a dark block below the walls only.
  cv::Mat photo(512, 1024, CV_8UC3, cv::Scalar(170, 170, 170));
  photo(cv::Rect(300, 0, 40, 512)).setTo(cv::Scalar(40, 40, 40));
  photo(cv::Rect(600, 300, 100, 212)).setTo(cv::Scalar(40, 40, 40));
  ASSERT_TRUE(cv::imwrite(dir + "/a.png", photo));
  std::ofstream(dir + "/list.csv") << "a.png,room\n";
  std::ofstream(dir + "/no_lower.ini") << "[camera]\nlower_band = false\nband_layers = 1\n";
  const auto extract = [&](const std::string& out, std::vector<std::string> config) {
    std::vector<std::string> args{"--images", dir + "/list.csv", "-o", dir + "/" + out};
    args.insert(args.end(), config.begin(), config.end());
    const Outcome o = Launch(*MakeFpExtractApp(), args);
    EXPECT_EQ(o.status, kExitOk) << o.err;
    return ReadWholeFile(dir + "/" + out);
  };
  const std::string profile = extract("default.fp", {});
  EXPECT_EQ(profile,
            extract("photos.fp", {"-c", test::SourceDir() + "/apps/fp-extract/photos.ini"}));
  const auto with_profile = ReadFingerprintFile(dir + "/default.fp");
  ASSERT_EQ(with_profile.size(), 1u);
  EXPECT_TRUE(HasRings(with_profile[0]));
  extract("no_lower.fp", {"-c", dir + "/no_lower.ini"});
  const auto without_lower = ReadFingerprintFile(dir + "/no_lower.fp");
  ASSERT_EQ(without_lower.size(), 1u);
  EXPECT_FALSE(HasRings(without_lower[0]));
  bool profiled = false;
  for (const Feature& f : without_lower[0].features) profiled |= !f.appearance.empty();
  EXPECT_TRUE(profiled) << "the edges keep the profile's appearance";
}

TEST(Tools, FpMatchRanksTheDemoFingerprints) {
  const std::string json = test::TempPath("match.json");
  const std::string demo = test::SourceDir() + "/datasets/demo/";
  testing::internal::CaptureStdout();
  const Outcome o = Launch(*MakeFpMatchApp(), {"-r", demo + "references.fp", "-q",
                                               demo + "queries.fp", "-k", "2", "--json", json});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(o.status, kExitOk) << o.err;
  // Every reference named by its label and its file and line; p said to be a relative score.
  EXPECT_EQ(out.rfind("p: a relative score", 0), 0u) << out;
  EXPECT_NE(out.find("label room_3 ("), std::string::npos) << out;
  EXPECT_NE(out.find("queries.fp:"), std::string::npos) << out;
  EXPECT_NE(out.find("  room_3 "), std::string::npos) << out;
  EXPECT_NE(out.find("references.fp:2 "), std::string::npos) << out;
  EXPECT_TRUE(mrpt::system::fileExists(json));
  EXPECT_NE(ReadWholeFile(json).find("\"file\": \"" + demo + "references.fp\""), std::string::npos);
  mrpt::system::deleteFile(json);
}

TEST(Tools, FpEvalLeavesOneOutOfTheDemoQueries) {
  // The demo queries: three places, three fingerprints each; every one a query against the
  // eight others.
  const std::string json = test::TempPath("eval.json");
  const std::string demo = test::SourceDir() + "/datasets/demo/";
  testing::internal::CaptureStdout();
  const Outcome o = Launch(
      *MakeFpEvalApp(), {"-i", demo + "queries.fp", "--protocol", "leave-one-out", "--json", json});
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_EQ(o.status, kExitOk) << o.err;
  EXPECT_NE(out.find("protocol: leave-one-out"), std::string::npos) << out;
  EXPECT_NE(out.find("9 references (each query's own entry held out), 9 queries"),
            std::string::npos)
      << out;
  const std::string report = ReadWholeFile(json);
  EXPECT_NE(report.find("\"protocol\": \"leave-one-out\""), std::string::npos) << report;
  mrpt::system::deleteFile(json);
}

TEST(Tools, ErrorsNameTheOptionOrTheFile) {
  EXPECT_EQ(Launch(*MakeFpMatchApp(), {"-r", "a.fp", "-q", "b.fp", "-k", "99999999999"}).status,
            kExitUsage);
  const Outcome missing = Launch(*MakeFpMatchApp(), {"-r", "no_such.fp", "-q", "b.fp"});
  EXPECT_EQ(missing.status, kExitFailure);
  EXPECT_NE(missing.err.find("no_such.fp"), std::string::npos) << missing.err;
  const Outcome eval = Launch(*MakeFpEvalApp(), {"-r", "first-per-label"});
  EXPECT_EQ(eval.status, kExitFailure);
  EXPECT_NE(eval.err.find("needs -i"), std::string::npos) << eval.err;
  const Outcome protocol = Launch(*MakeFpEvalApp(), {"-i", "x.fp", "--protocol", "every-other"});
  EXPECT_EQ(protocol.status, kExitFailure);
  EXPECT_NE(protocol.err.find("--protocol: unknown protocol 'every-other'"), std::string::npos)
      << protocol.err;
  const Outcome rooms =
      Launch(*MakeFpSimulateApp(), {"-f", "plan.png", "--rooms", "abc", "-o", "x"});
  EXPECT_EQ(rooms.status, kExitFailure);
  EXPECT_NE(rooms.err.find("--rooms 'abc'"), std::string::npos) << rooms.err;
  const Outcome kind =
      Launch(*MakeFpSimulateApp(), {"-f", "plan.png", "--room-kind", "largest", "-o", "x"});
  EXPECT_EQ(kind.status, kExitUsage);
  EXPECT_NE(kind.err.find("--room-kind 'largest'"), std::string::npos) << kind.err;
  const Outcome size =
      Launch(*MakeFpSimulateApp(), {"-f", "p.png", "--panorama", "10y5", "-o", "x"});
  EXPECT_EQ(size.status, kExitFailure);
  EXPECT_NE(size.err.find("--panorama: '10y5'"), std::string::npos) << size.err;
  const Outcome both =
      Launch(*MakeFpExtractApp(), {"-i", "a.rawlog", "--images", "b.csv", "-o", "x"});
  EXPECT_EQ(both.status, kExitUsage) << both.err;
}

// A tour of the demo office without a truth file: fp-calibrate associates the passes by the
// (scan-matched) odometry, fits, and writes the user's base config back with only the fitted
// values changed, under a header that names the input.
TEST(Tools, FpCalibrateWithoutTruthAssociatesPassesByOdometryAndKeepsTheBaseConfig) {
  const std::string rawlog = test::TempPath("tour.rawlog");
  const std::string office = test::SourceDir() + "/datasets/small_office/";
  ASSERT_EQ(Launch(*MakeFpSimulateApp(), {"-f", office + "small_office.png", "--rooms-image",
                                          office + "small_office_gt_segmentation.png", "-w", "path",
                                          "--seed", "1", "-o", rawlog})
                .status,
            kExitOk);
  const std::string base = test::TempPath("base.ini");
  const std::string base_text =
      "# my robot's settings: keep this comment\n"
      "[matching]\n"
      "; a hand-set cost\n"
      "occlusion_cost = 0.55\n"
      "[uncertainty]\n"
      "edge_low_bound = 20\n";
  WriteFileAtomically(base, base_text);
  const std::string out = test::TempPath("calibrated.ini");
  const std::string json = test::TempPath("calibration.json");
  testing::internal::CaptureStdout();
  // --fit likelihood: the bounds are always written (the recognition fit's keys only when it
  // recognises more held-out places, tested below).
  const Outcome o = Launch(*MakeFpCalibrateApp(), {"-i", rawlog, "-c", base, "-o", out, "--json",
                                                   json, "--fit", "likelihood"});
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(o.status, kExitOk) << o.err;
  const std::string ini = ReadWholeFile(out);
  // The header names the tool, the input and how passes were associated.
  EXPECT_EQ(ini.rfind("# fp-calibrate, ", 0), 0u) << ini;
  EXPECT_NE(ini.find("fitted from experience " + rawlog +
                     ", passes associated by pose "
                     "(odometry)"),
            std::string::npos)
      << ini;
  EXPECT_NE(ini.find("# base: " + base), std::string::npos) << ini;
  // Every line of the base is kept but the fitted values.
  EXPECT_NE(ini.find("\n# my robot's settings: keep this comment\n[matching]\n; a hand-set "
                     "cost\nocclusion_cost = 0.55\n"),
            std::string::npos)
      << ini;
  EXPECT_NE(ini.find("\n[uncertainty]\nedge_low_bound = "), std::string::npos) << ini;
  EXPECT_EQ(ini.find("edge_low_bound = 20\n"), std::string::npos) << ini;
  EXPECT_NE(ini.find("edge_high_bound = "), std::string::npos) << ini;
  const Config calibrated = LoadConfig(out);
  EXPECT_EQ(calibrated.matching.occlusion_cost, 0.55);  // not fitted: the user's value
  EXPECT_FALSE(calibrated.uncertainty.edge == UncertaintyModel().edge);
  const std::string report = ReadWholeFile(json);
  for (const char* key : {"\"association\": \"pose (odometry)\"", "\"held_out\": {",
                          "\"held_out_log_likelihood_after\"", "\"value_min\""}) {
    EXPECT_NE(report.find(key), std::string::npos) << key << "\n" << report;
  }
  EXPECT_EQ(report.find("\"matcher\""), std::string::npos) << report;  // no recognition fit

  // The default (--fit both): the report says which parameters the matcher is given, and the
  // INI holds exactly those: the recognition fit's keys (over the likelihood's), or, with the
  // base kept, the user's lines unchanged.
  testing::internal::CaptureStdout();
  const Outcome both =
      Launch(*MakeFpCalibrateApp(), {"-i", rawlog, "-c", base, "-o", out, "--json", json});
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(both.status, kExitOk) << both.err;
  const std::string both_ini = ReadWholeFile(out);
  const std::string both_report = ReadWholeFile(json);
  const bool recognition_kept =
      both_report.find("\"kept\": \"recognition fit\"") != std::string::npos;
  EXPECT_TRUE(recognition_kept || both_report.find("\"kept\": \"base\"") != std::string::npos)
      << both_report;
  if (recognition_kept) {
    EXPECT_NE(both_ini.find("[matching] occlusion_cost"), std::string::npos) << both_ini;
    EXPECT_NE(both_ini.find("probability_temperature = "), std::string::npos) << both_ini;
  } else {
    EXPECT_EQ(both_ini.find("[uncertainty] edge_low_bound"), std::string::npos) << both_ini;
    EXPECT_EQ(both_ini.find("[matching] occlusion_cost"), std::string::npos) << both_ini;
    EXPECT_NE(both_ini.find("occlusion_cost = 0.55\n[uncertainty]\nedge_low_bound = 20\n"),
              std::string::npos)
        << both_ini;
  }
}

// With --hold-out 0 there is no held-out revisit: the matcher is chosen on the fitted ones
// (each candidate scored on them), not on an empty set that would keep the base always.
TEST(Tools, FpCalibrateWithoutHeldOutRevisitsChoosesTheMatcherOnTheFittedOnes) {
  const std::string demo = test::SourceDir() + "/datasets/demo/";
  const std::string out = test::TempPath("calibrated.ini");
  const std::string json = test::TempPath("calibration.json");
  testing::internal::CaptureStdout();
  const Outcome o = Launch(*MakeFpCalibrateApp(), {"-i", demo + "queries.fp", "-o", out, "--json",
                                                   json, "--hold-out", "0"});
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(o.status, kExitOk) << o.err;
  const std::string report = ReadWholeFile(json);
  const std::size_t at = report.find("\"matcher\"");
  ASSERT_NE(at, std::string::npos) << report;
  EXPECT_EQ(report.find("\"queries\": 0,", at), std::string::npos) << report.substr(at);
}

// Without -c the base is the commented defaults: their comments are in the output.
TEST(Tools, FpCalibrateWritesIntoTheCommentedDefaultsWithoutABase) {
  const std::string demo = test::SourceDir() + "/datasets/demo/";
  const std::string out = test::TempPath("calibrated.ini");
  testing::internal::CaptureStdout();
  const Outcome o = Launch(*MakeFpCalibrateApp(), {"-i", demo + "queries.fp", "-o", out});
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(o.status, kExitOk) << o.err;
  const std::string ini = ReadWholeFile(out);
  EXPECT_NE(ini.find("# base: the defaults"), std::string::npos) << ini;
  EXPECT_NE(ini.find("# Paper §3: u = min if value <= low_bound"), std::string::npos) << ini;
  EXPECT_NO_THROW(LoadConfig(out));
}

// Four drawn photos of two places (posts on a grey wall, the second place's posts elsewhere and
// its walls tinted), each place's second photo turned by a quarter: their list, fingerprints and
// descriptors as fp-extract --images --descriptors writes them.
struct DrawnPhotos {
  std::string dir, list, fp, desc;
};
DrawnPhotos DrawPhotos(const std::string& name) {
  DrawnPhotos d;
  d.dir = test::TempPath(name);
  mrpt::system::createDirectory(d.dir);
  std::string csv;
  for (int place = 0; place < 2; ++place) {
    cv::Mat photo(512, 1024, CV_8UC3,
                  place == 0 ? cv::Scalar(170, 170, 170) : cv::Scalar(150, 170, 200));
    for (const int x : place == 0 ? std::vector<int>{100, 300, 700} : std::vector<int>{200, 500}) {
      photo(cv::Rect(x, 0, 30, 512)).setTo(cv::Scalar(40, 40, 40));
    }
    photo(cv::Rect(600, 300, 100, 212)).setTo(cv::Scalar(30, 90, 160));
    for (int turn = 0; turn < 2; ++turn) {
      // A new matrix: hconcat into one that shares the photo's pixels would overlap them.
      cv::Mat turned;
      if (turn == 1) {
        cv::hconcat(photo.colRange(256, 1024), photo.colRange(0, 256), turned);
      } else {
        turned = photo;
      }
      const std::string file = "p" + std::to_string(place) + std::to_string(turn) + ".png";
      EXPECT_TRUE(cv::imwrite(d.dir + "/" + file, turned));
      csv += file + ",place" + std::to_string(place) + "\n";
    }
  }
  d.list = d.dir + "/list.csv";
  d.fp = d.dir + "/photos.fp";
  d.desc = d.dir + "/photos.desc";
  std::ofstream(d.list) << csv;
  const Outcome o =
      Launch(*MakeFpExtractApp(), {"--images", d.list, "-o", d.fp, "--descriptors", d.desc});
  EXPECT_EQ(o.status, kExitOk) << o.err;
  return d;
}

// fp-calibrate --images: the colour weight fitted on the photos, written into the photos' profile
// (so that the same file serves fp-extract, fp-eval and fp-match) under a header, and its report;
// a drive's options are refused, and so is a list in which no place has two photos.
TEST(Tools, FpCalibrateImagesFitsTheColourWeightIntoThePhotosProfile) {
  const DrawnPhotos photos = DrawPhotos("calibrate_photos");
  const std::string out = photos.dir + "/fit.ini";
  const std::string json = photos.dir + "/fit.json";
  testing::internal::CaptureStdout();
  const Outcome o =
      Launch(*MakeFpCalibrateApp(), {"--images", photos.list, "-o", out, "--json", json});
  const std::string text = testing::internal::GetCapturedStdout();
  ASSERT_EQ(o.status, kExitOk) << o.err;
  EXPECT_NE(text.find("colour weight of the recommended recogniser"), std::string::npos) << text;
  const std::string ini = ReadWholeFile(out);
  EXPECT_EQ(ini.rfind("# fp-calibrate, ", 0), 0u) << ini;
  EXPECT_NE(ini.find("# fitted: [matching] colour_weight"), std::string::npos) << ini;
  EXPECT_NE(ini.find("\nband_layers = 5\n"), std::string::npos) << "the profile's keys: " << ini;
  const Config fitted = LoadConfigOver(out, PhotosProfile());
  EXPECT_EQ(FormatConfig(LoadConfigOver(out, Config())), FormatConfig(fitted))
      << "the file holds the profile";
  const std::string report = ReadWholeFile(json);
  char after[64];
  std::snprintf(after, sizeof(after), "\"after\": %g", fitted.matching.colour_weight);
  EXPECT_NE(report.find(after), std::string::npos) << after << "\n" << report;
  EXPECT_NE(report.find("\"queries\": 4"), std::string::npos) << report;
  EXPECT_NE(report.find("\"cross_validated\""), std::string::npos) << report;

  const Outcome drive_option =
      Launch(*MakeFpCalibrateApp(), {"--images", photos.list, "-o", out, "--fit", "recognition"});
  EXPECT_EQ(drive_option.status, kExitFailure);
  EXPECT_NE(drive_option.err.find("--fit: only for a drive's fits"), std::string::npos)
      << drive_option.err;
  const std::string single = photos.dir + "/single.csv";
  std::ofstream(single) << "p00.png,one\np10.png,two\n";
  const Outcome nothing = Launch(*MakeFpCalibrateApp(), {"--images", single, "-o", out});
  EXPECT_EQ(nothing.status, kExitFailure);
  EXPECT_NE(nothing.err.find(single + ": no place (label) has two entries"), std::string::npos)
      << nothing.err;
  EXPECT_EQ(Launch(*MakeFpCalibrateApp(), {"--images", single, "-i", "x.fp", "-o", out}).status,
            kExitUsage);

  // The same fit on fingerprints already extracted, into the commented defaults.
  testing::internal::CaptureStdout();
  const Outcome extracted = Launch(*MakeFpCalibrateApp(), {"-i", photos.fp, "--descriptors",
                                                           photos.desc, "-o", out, "--json", json});
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(extracted.status, kExitOk) << extracted.err;
  const std::string from_fp = ReadWholeFile(out);
  EXPECT_NE(from_fp.find("# base: the defaults"), std::string::npos) << from_fp;
  EXPECT_NE(from_fp.find("\ncolour_weight = "), std::string::npos) << from_fp;
  EXPECT_EQ(LoadConfig(out).matching.colour_weight, fitted.matching.colour_weight)
      << "the same photos, the same weight";
  const Outcome rawlog =
      Launch(*MakeFpCalibrateApp(), {"-i", "tour.rawlog", "--descriptors", photos.desc, "-o", out});
  EXPECT_EQ(rawlog.status, kExitFailure);
  EXPECT_NE(rawlog.err.find("--descriptors: only with a fingerprint file"), std::string::npos)
      << rawlog.err;
}

// fp-eval names the row to trust: the fused row with a camera's colour histograms and a colour
// weight, the matcher with uncertainty otherwise; --per-query lists that row query by query.
TEST(Tools, FpEvalNamesTheRecommendedRow) {
  const DrawnPhotos photos = DrawPhotos("eval_photos");
  const std::string json = photos.dir + "/eval.json";
  const auto eval = [&](std::vector<std::string> more) {
    std::vector<std::string> args{"-i", photos.fp, "--protocol", "leave-one-out", "--json", json};
    args.insert(args.end(), more.begin(), more.end());
    testing::internal::CaptureStdout();
    const Outcome o = Launch(*MakeFpEvalApp(), args);
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_EQ(o.status, kExitOk) << o.err;
    return out;
  };
  const std::string fused = eval({"--descriptors", photos.desc, "--per-query"});
  EXPECT_NE(fused.find("recommended: global_alignment_uncertainty_colour (the fingerprint fused "
                       "with the colour histogram, colour weight 0.3 from [matching] "
                       "colour_weight, unfitted"),
            std::string::npos)
      << fused;
  // The headline row: the first of the table.
  EXPECT_NE(fused.find("heading err\nglobal_alignment_uncertainty_colour "), std::string::npos)
      << fused;
  EXPECT_NE(fused.find("per query, global_alignment_uncertainty_colour:"), std::string::npos)
      << fused;
  EXPECT_NE(fused.find("place1  "), std::string::npos) << fused;
  const std::string report = ReadWholeFile(json);
  EXPECT_NE(report.find("\"recommended\": \"global_alignment_uncertainty_colour\""),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("\"per_query\""), std::string::npos) << report;
  const std::string zero = photos.dir + "/zero.ini";
  std::ofstream(zero) << "[matching]\ncolour_weight = 0\n";
  const std::string alone = eval({"--descriptors", photos.desc, "-c", zero});
  EXPECT_NE(alone.find("recommended: global_alignment_uncertainty (colour weight 0 from "
                       "[matching] colour_weight of " +
                       zero + ": the fingerprint alone)"),
            std::string::npos)
      << alone;
  EXPECT_EQ(alone.find("global_alignment_uncertainty_colour"), std::string::npos) << alone;
  EXPECT_NE(ReadWholeFile(json).find("\"recommended\": \"global_alignment_uncertainty\""),
            std::string::npos);
  const std::string other = eval({"-m", "min_energy"});
  EXPECT_NE(other.find("recommended: global_alignment_uncertainty, not run"), std::string::npos)
      << other;
  EXPECT_NE(ReadWholeFile(json).find("\"recommended\": null"), std::string::npos);
}

// fp-match ranks photos by the recommended recogniser when given their descriptors, and says
// what it lacks when not; the fused ranking can also be asked for by name, never without colour.
TEST(Tools, FpMatchRanksPhotosByTheRecommendedRecogniser) {
  const DrawnPhotos photos = DrawPhotos("match_photos");
  std::string notes;  // what the tool said on stderr besides an error
  const auto match = [&](std::vector<std::string> more, Outcome* outcome) {
    std::vector<std::string> args{"-r", photos.fp, "-q", photos.fp, "-k", "2"};
    args.insert(args.end(), more.begin(), more.end());
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    *outcome = Launch(*MakeFpMatchApp(), args);
    notes = testing::internal::GetCapturedStderr();
    return testing::internal::GetCapturedStdout();
  };
  Outcome o{};
  const std::string fused = match({"--descriptors", photos.desc}, &o);
  EXPECT_EQ(o.status, kExitOk) << o.err;
  EXPECT_NE(fused.find("), global_alignment_uncertainty_colour:"), std::string::npos) << fused;
  EXPECT_EQ(fused.find("), global_alignment_uncertainty:"), std::string::npos) << fused;
  const std::string alone = match({}, &o);
  EXPECT_EQ(o.status, kExitOk) << o.err;
  EXPECT_NE(alone.find("), global_alignment_uncertainty:"), std::string::npos) << alone;
  EXPECT_NE(notes.find("given by --descriptors"), std::string::npos) << notes;
  match({"-m", "global_alignment_uncertainty_colour"}, &o);
  EXPECT_EQ(o.status, kExitFailure);
  EXPECT_NE(o.err.find("needs the colour histograms"), std::string::npos) << o.err;
  match({"-m", "global_alignment_uncertanity"}, &o);
  EXPECT_EQ(o.status, kExitFailure);
  EXPECT_NE(o.err.find("unknown matcher 'global_alignment_uncertanity'"), std::string::npos)
      << o.err;
}

}  // namespace
}  // namespace fp
