// fp-calibrate: fits the uncertainty bounds of paper §3 from experience (passes through the same
// places) by maximum likelihood, and the bounds, alignment costs and τ discriminatively, with
// Ceres, and writes them into the base config (comments kept) that the other tools read.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "fp/calibration/discriminative_fit.h"
#include "fp/calibration/experience.h"
#include "fp/calibration/new_place_fit.h"
#include "fp/common/atomic_file.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"
#include "fp/report/calibration_report.h"
#include "fp/tools/apps.h"

namespace fp {
namespace {

// Now as ISO 8601 in UTC, e.g. 2026-12-20T10:15:00Z.
std::string IsoDateNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

class FpCalibrateApp : public App {
 public:
  FpCalibrateApp()
      : App("fp-calibrate",
            "fp-calibrate: fits low/high (and optionally min/max) of the uncertainty model per "
            "feature type by the likelihood of re-observation, and the bounds, the alignment's "
            "costs and tau so that revisits are matched to their own place, from experience: a "
            "rawlog with revisits (fingerprints are extracted at its places, [extract]; poses "
            "from --truth, else the scan-matched odometry) or a time-ordered fingerprint file "
            "(.fp), in which places are passed more than once."),
        input_("i", "input", "Experience: a rawlog, or time-ordered fingerprints (.fp)", true, "",
               "EXPERIENCE.rawlog", cmd()),
        truth_("t", "truth", "Rawlog input: its ground truth (passes associated by true pose)",
               false, "", "T.truth", cmd()),
        config_("c", "config", "Base INI config", false, "", "BASE.ini", cmd()),
        output_("o", "output", "Calibrated INI config to write", true, "", "CALIBRATED.ini", cmd()),
        json_("", "json", "Write the report as JSON", false, "", "REPORT.json", cmd()),
        plot_("", "plot", "Write the fitted curves as PNG", false, "", "FIT.png", cmd()),
        fit_min_max_("", "fit-min-max", "Also fit min and max per type", cmd()),
        associate_("", "associate",
                   "Same place by 'label' or by 'pose' (within --radius); default: pose for a "
                   "rawlog (the truth pose, else odometry), label for a .fp file",
                   false, "", "label|pose", cmd()),
        radius_("", "radius", "Same-place radius for --associate pose (m)", false, 0.5, "M", cmd()),
        apart_("", "min-frames-apart",
               "--associate pose and the new-place fit: frames between two passes", false, 10, "K",
               cmd()),
        fit_("", "fit",
             "What to fit: 'likelihood' (u predicts re-observation), 'recognition' (bounds, "
             "costs and tau so that revisits are matched to their own place, then the "
             "likelihood of a new place), or 'both' (recognition's keys win); the recognition "
             "fit is written only when it recognises more held-out revisits than the base",
             false, "both", "likelihood|recognition|both", cmd()),
        place_radius_(
            "", "place-radius",
            "Recognition fit without labels, and the new-place fit: one place per this radius (m)",
            false, 2.0, "M", cmd()),
        iterations_("", "iterations", "Recognition fit: at most this many solver iterations", false,
                    25, "N", cmd()),
        hold_out_("", "hold-out",
                  "Share of the revisits (the last ones in time) kept out of the fit and scored "
                  "apart, in [0, 0.9]",
                  false, 0.25, "F", cmd()),
        heading_window_("", "heading-window",
                        "Recognition fit: the robot's heading will be known to within +-DEG "
                        "(fp-eval --heading-window): the fit matches within it too, from the "
                        "fingerprints' poses (default: all rotations)",
                        false, -1.0, "DEG", cmd()) {}

  void Run() override {
    const std::string& in = input_.getValue();
    const bool is_fp = in.size() >= 3 && in.compare(in.size() - 3, 3, ".fp") == 0;
    if (is_fp && truth_.isSet()) throw Error("--truth: only with a rawlog input");
    // Every output checked before the experience is read and fitted.
    for (const std::string& out : {output_.getValue(), json_.getValue(), plot_.getValue()}) {
      if (!out.empty()) CheckWritable(out);
    }
    if (fit_.getValue() != "likelihood" && fit_.getValue() != "recognition" &&
        fit_.getValue() != "both") {
      throw Error("--fit: '" + fit_.getValue() + "' is none of likelihood, recognition, both");
    }
    const double hold_out = hold_out_.getValue();
    if (!(hold_out >= 0.0 && hold_out <= 0.9)) {
      throw Error("--hold-out: " + std::to_string(hold_out) + " is not in [0, 0.9]");
    }
    if (heading_window_.isSet()) {
      heading_window_rad_ = HeadingWindowRadians("--heading-window", heading_window_.getValue());
    }
    const Config cfg = LoadConfig(config_.getValue());
    const ExperienceOptions eo = Association(is_fp);
    std::vector<Fingerprint> sequence;
    if (is_fp) {
      sequence = ReadFingerprintFile(in);
    } else {
      ExtractionStats stats;
      // Without truth, the passes are told apart by the drive estimate topo-slam uses.
      sequence = ExtractFromRawlog(in, truth_.getValue(), cfg, stats, {}, nullptr,
                                   OdometrySource::kScanMatched);
    }
    const auto samples = CollectExperience(sequence, eo, cfg.matching);
    std::cerr << "fp-calibrate: " << sequence.size() << " fingerprints, " << samples.size()
              << " re-observation samples\n";
    if (samples.empty()) {
      throw Error(in + ": no place is passed twice (check --associate), nothing to fit");
    }
    std::vector<ReobservationSample> fit, held_out;
    HoldOut(samples, hold_out, fit, held_out);
    std::cerr << "fp-calibrate: " << fit.size() << " samples fitted, " << held_out.size()
              << " held out\n";
    CalibrationOptions co;
    co.fit_min_max = fit_min_max_.getValue();
    std::vector<TypeCalibration> per_type;
    const UncertaintyModel calibrated = Calibrate(fit, cfg.uncertainty, co, &per_type);
    ScoreHeldOut(held_out, per_type);
    const CalibrationInput about = Describe(in, is_fp, sequence, eo, hold_out);
    std::optional<DiscriminativeResult> recognition;
    std::optional<NewPlaceFit> new_place;
    // What the matcher is given: the recognition fit only when it recognises more held-out
    // queries than the base (MostRecognising); else the base, and then not the likelihood
    // fit's bounds either, which recognised fewer places than the base where they were given
    // to the matcher alone (docs/design.md "Keeping a fit only when it recognises more").
    std::vector<RecognitionCandidate> candidates;
    std::size_t kept = 0;
    if (fit_.getValue() != "likelihood") {
      const RecognitionPlaces places = PlacesOf(sequence, eo, hold_out);
      recognition = FitRecognition(sequence, places, cfg);
      std::cerr << "fp-calibrate: recognition: " << recognition->message << "\n";
      const MatchingParameters base{cfg.uncertainty, cfg.matching};
      std::size_t judged_from = places.held_out_from;
      const auto held_out = [&](const MatchingParameters& m) {
        return ScoreRecognition(sequence, places.of, judged_from, sequence.size(), cfg.uncertainty,
                                m, heading_window_rad_);
      };
      candidates.push_back({"base", base, held_out(base)});
      // Without held-out revisits (--hold-out 0, a short drive) the fitted ones judge, as they
      // do the fit's early stopping.
      if (candidates[0].held_out.queries == 0) {
        judged_from = 0;
        candidates[0].held_out = held_out(base);
        std::cerr
            << "fp-calibrate: no held-out revisit: the matcher is chosen on the fitted ones\n";
      }
      if (recognition->fitted) {
        candidates.push_back({"recognition fit", recognition->after, held_out(recognition->after)});
      }
      kept = MostRecognising(candidates);
      std::cerr << "fp-calibrate: the matcher is given the " << candidates[kept].name << "\n";
      new_place = FitNewPlace(sequence, cfg, candidates[kept].parameters, hold_out);
      std::cerr << "fp-calibrate: new place: " << new_place->message << "\n";
    }
    // The likelihood fit's keys: with --fit likelihood, and with --fit both under the kept
    // recognition fit's (the keys that fit does not move keep them).
    const bool recognition_kept = !candidates.empty() && kept > 0;
    const bool likelihood_keys =
        candidates.empty() || (recognition_kept && fit_.getValue() == "both");
    const DiscriminativeResult* recognition_keys = recognition_kept ? &*recognition : nullptr;
    const std::vector<TypeCalibration> no_types;
    WriteFileAtomically(output_.getValue(),
                        CalibratedConfig(calibrated, likelihood_keys ? per_type : no_types,
                                         recognition_keys, new_place, about));
    std::cout << FormatCalibrationText(per_type);
    if (recognition) std::cout << FormatRecognitionText(*recognition);
    if (!candidates.empty()) std::cout << FormatMatcherChoiceText(candidates, kept);
    if (new_place) std::cout << FormatNewPlaceText(*new_place);
    if (!json_.getValue().empty()) {
      WriteFileAtomically(
          json_.getValue(),
          FormatCalibrationJson(per_type, about, recognition ? &*recognition : nullptr,
                                new_place ? &*new_place : nullptr,
                                candidates.empty() ? nullptr : &candidates, kept));
    }
    if (!plot_.getValue().empty()) {
      WriteFileAtomically(plot_.getValue(), RenderCalibrationPng(per_type, samples));
    }
  }

 private:
  // The places of the recognition fit and of its held-out score: the fingerprints' labels
  // (truth rooms, a .fp file's labels) or, associating by pose, clusters within
  // --place-radius; the last --hold-out of the drive is held out.
  struct RecognitionPlaces {
    std::vector<std::string> of;
    std::size_t held_out_from = 0;
  };
  RecognitionPlaces PlacesOf(const std::vector<Fingerprint>& sequence, const ExperienceOptions& eo,
                             double hold_out) {
    RecognitionPlaces p;
    bool labelled = false;
    for (const Fingerprint& f : sequence) labelled = labelled || !f.label.empty();
    if (labelled &&
        (truth_.isSet() || eo.association == ExperienceOptions::Association::kByLabel)) {
      for (const Fingerprint& f : sequence) p.of.push_back(f.label);
    } else {
      p.of = PlacesByPose(sequence, place_radius_.getValue());
    }
    p.held_out_from = static_cast<std::size_t>(
        std::floor((1.0 - hold_out) * static_cast<double>(sequence.size())));
    return p;
  }

  // The discriminative fit (discriminative_fit.h), stopped early on the held-out queries.
  DiscriminativeResult FitRecognition(const std::vector<Fingerprint>& sequence,
                                      const RecognitionPlaces& places, const Config& cfg) {
    DiscriminativeOptions o;
    o.max_iterations = iterations_.getValue();
    o.heading_window = heading_window_rad_;
    return FitDiscriminatively(sequence, places.of, places.held_out_from, cfg.uncertainty,
                               {cfg.uncertainty, cfg.matching}, o);
  }

  // The likelihood of a place not in the map (new_place_fit.h), under the matcher kept (the
  // recognition fit or the base): places are clusters of poses within --place-radius (topo-slam's
  // places, not rooms), else the labels when the fingerprints have no pose; a revisit is at
  // least --min-frames-apart after its place's first fingerprint.
  NewPlaceFit FitNewPlace(const std::vector<Fingerprint>& sequence, const Config& cfg,
                          const MatchingParameters& matcher, double hold_out) {
    bool posed = false;
    for (const Fingerprint& f : sequence) posed = posed || f.pose.has_value();
    std::vector<std::string> places;
    if (posed) {
      places = PlacesByPose(sequence, place_radius_.getValue());
    } else {
      for (const Fingerprint& f : sequence) places.push_back(f.label);
    }
    NewPlaceOptions o;
    o.prior_count = cfg.localization.observation.new_place_prior_count;
    o.evidence_features = cfg.localization.observation.fingerprint_evidence_features;
    o.min_events_apart = apart_.getValue();
    const auto held_out_from = static_cast<std::size_t>(
        std::floor((1.0 - hold_out) * static_cast<double>(sequence.size())));
    return FitNewPlaceLikelihood(sequence, places, held_out_from, cfg.uncertainty, matcher,
                                 cfg.map_update.new_node_dissimilarity, o);
  }

  // What the fit was made from (the report's "input", the INI's header).
  CalibrationInput Describe(const std::string& in, bool is_fp,
                            const std::vector<Fingerprint>& sequence, const ExperienceOptions& eo,
                            double hold_out) {
    CalibrationInput about;
    about.experience = in;
    about.truth = truth_.getValue();
    if (eo.association == ExperienceOptions::Association::kByLabel) {
      about.association = "label";
    } else {
      // A .fp file's poses are whatever it carries; a rawlog's the truth's, else odometry's.
      about.association = is_fp ? "pose" : truth_.isSet() ? "pose (truth)" : "pose (odometry)";
      about.same_place_radius = eo.same_place_radius;
    }
    about.fingerprints = sequence.size();
    about.held_out_fraction = hold_out;
    if (heading_window_.isSet()) about.heading_window_deg = heading_window_.getValue();
    about.date = IsoDateNow();
    return about;
  }

  // The base config (-c, else the commented defaults) with only the fitted keys replaced,
  // under a header that says what fitted them from what.
  std::string CalibratedConfig(const UncertaintyModel& calibrated,
                               const std::vector<TypeCalibration>& per_type,
                               const DiscriminativeResult* recognition,
                               const std::optional<NewPlaceFit>& new_place,
                               const CalibrationInput& about) {
    std::vector<std::string> keys;
    std::vector<IniSetting> settings;
    for (const TypeCalibration& t : per_type) {
      if (!t.fitted) continue;
      const std::string prefix(TypeName(t.type));
      keys.push_back(prefix + "_low_bound");
      keys.push_back(prefix + "_high_bound");
      if (fit_min_max_.getValue()) {
        keys.push_back(prefix + "_min");
        keys.push_back(prefix + "_max");
      }
    }
    settings = SectionSettings(calibrated, keys);
    // The recognition fit's keys win over the likelihood's.
    if (recognition && recognition->fitted) {
      std::vector<std::string> u_keys, cost_keys;
      for (const auto& [section, key] : recognition->fitted_keys) {
        (section == UncertaintyModel::kSection ? u_keys : cost_keys).push_back(key);
      }
      std::vector<IniSetting> more = SectionSettings(recognition->after.uncertainty, u_keys);
      const std::vector<IniSetting> costs = SectionSettings(recognition->after.costs, cost_keys);
      more.insert(more.end(), costs.begin(), costs.end());
      for (const IniSetting& m : more) {
        auto it = std::find_if(settings.begin(), settings.end(), [&](const IniSetting& s) {
          return s.section == m.section && s.key == m.key;
        });
        if (it == settings.end()) {
          settings.push_back(m);
        } else {
          *it = m;
        }
      }
    }
    if (new_place && new_place->fitted) {
      MapUpdateOptions mapping;
      mapping.new_node_dissimilarity = new_place->after;
      const std::vector<IniSetting> more = SectionSettings(mapping, {"new_node_dissimilarity"});
      settings.insert(settings.end(), more.begin(), more.end());
    }
    std::string fitted;
    for (const IniSetting& k : settings) {
      fitted += (fitted.empty() ? "" : ", ") + ("[" + k.section + "] " + k.key);
    }
    const std::string base = config_.getValue();
    std::vector<std::string> header = {
        "fp-calibrate, " + about.date + ": fitted from experience " + about.experience +
            (about.truth.empty() ? "" : " with truth " + about.truth) + ", passes associated by " +
            about.association + KnownHeadingText(about),
        "base: " + (base.empty() ? "the defaults (apps/topo-slam/topo-slam.ini)" : base),
        "fitted: " + (fitted.empty() ? "nothing (every type kept its base)" : fitted)};
    return IniCommentBlock(header) + "\n" + ConfigWithSettings(base, settings);
  }

  // ", recognition matched within +-15 deg of the poses' heading", or "" over all rotations.
  static std::string KnownHeadingText(const CalibrationInput& about) {
    if (!about.heading_window_deg) return "";
    char text[96];
    std::snprintf(text, sizeof(text), ", recognition matched within +-%g deg of the poses' heading",
                  *about.heading_window_deg);
    return text;
  }

  // How passes through the same place are found: by label or by pose (--associate).
  ExperienceOptions Association(bool is_fp) {
    ExperienceOptions eo;
    const std::string how =
        associate_.getValue().empty() ? (is_fp ? "label" : "pose") : associate_.getValue();
    if (how == "pose") {
      eo.association = ExperienceOptions::Association::kByPose;
    } else if (how != "label") {
      throw Error("--associate: '" + how + "' is neither label nor pose");
    }
    eo.same_place_radius = radius_.getValue();
    eo.min_frames_apart = apart_.getValue();
    return eo;
  }

  TCLAP::ValueArg<std::string> input_, truth_, config_, output_, json_, plot_;
  TCLAP::SwitchArg fit_min_max_;
  TCLAP::ValueArg<std::string> associate_;
  TCLAP::ValueArg<double> radius_;
  TCLAP::ValueArg<int> apart_;
  TCLAP::ValueArg<std::string> fit_;
  TCLAP::ValueArg<double> place_radius_;
  TCLAP::ValueArg<int> iterations_;
  TCLAP::ValueArg<double> hold_out_;
  TCLAP::ValueArg<double> heading_window_;
  std::optional<double> heading_window_rad_;  // radians, from --heading-window
};

}  // namespace

std::unique_ptr<App> MakeFpCalibrateApp() {
  return std::make_unique<FpCalibrateApp>();
}

}  // namespace fp
