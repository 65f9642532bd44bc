#include "fp/pipeline/calibration_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

#include <mrpt/config/CConfigFileMemory.h>

#include "fp/calibration/discriminative_fit.h"
#include "fp/calibration/experience.h"
#include "fp/calibration/new_place_fit.h"
#include "fp/common/error.h"
#include "fp/matching/heading_window.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"
#include "fp/report/calibration_report.h"

namespace fp {
namespace {

// Now as ISO 8601 in UTC (YYYY-MM-DDThh:mm:ssZ).
std::string IsoDateNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

bool IsFingerprintFile(const std::string& path) {
  return path.size() >= 3 && path.compare(path.size() - 3, 3, ".fp") == 0;
}

std::size_t HeldOutFrom(std::size_t fingerprints, double hold_out) {
  return static_cast<std::size_t>(std::floor((1.0 - hold_out) * static_cast<double>(fingerprints)));
}

// How passes through the same place are found: by label or by pose (--associate).
ExperienceOptions Association(const CalibrationRunOptions& o, bool is_fp) {
  ExperienceOptions eo;
  const std::string how = o.associate.empty() ? (is_fp ? "label" : "pose") : o.associate;
  if (how == "pose") {
    eo.association = ExperienceOptions::Association::kByPose;
  } else if (how != "label") {
    throw Error("--associate: '" + how + "' is neither label nor pose");
  }
  eo.same_place_radius = o.radius;
  eo.min_frames_apart = o.min_frames_apart;
  return eo;
}

// The places of the recognition fit and of its held-out score: the fingerprints' labels (truth
// rooms, a .fp file's labels) or, associating by pose, clusters within place_radius; the last
// hold_out of the drive is held out.
struct RecognitionPlaces {
  std::vector<std::string> of;
  std::size_t held_out_from = 0;
};
RecognitionPlaces PlacesOf(const CalibrationRunOptions& o, const std::vector<Fingerprint>& sequence,
                           const ExperienceOptions& eo) {
  RecognitionPlaces p;
  bool labelled = false;
  for (const Fingerprint& f : sequence) labelled = labelled || !f.label.empty();
  if (labelled &&
      (!o.truth.empty() || eo.association == ExperienceOptions::Association::kByLabel)) {
    for (const Fingerprint& f : sequence) p.of.push_back(f.label);
  } else {
    p.of = PlacesByPose(sequence, o.place_radius);
  }
  p.held_out_from = HeldOutFrom(sequence.size(), o.hold_out);
  return p;
}

// The likelihood of a place not in the map (new_place_fit.h), under the matcher kept (the
// recognition fit or the base): places are clusters of poses within place_radius (topo-slam's
// places, not rooms), else the labels when the fingerprints have no pose; a revisit is at least
// min_frames_apart after its place's first fingerprint.
NewPlaceFit FitNewPlace(const CalibrationRunOptions& o, const std::vector<Fingerprint>& sequence,
                        const Config& cfg, const MatchingParameters& matcher) {
  bool posed = false;
  for (const Fingerprint& f : sequence) posed = posed || f.pose.has_value();
  std::vector<std::string> places;
  if (posed) {
    places = PlacesByPose(sequence, o.place_radius);
  } else {
    for (const Fingerprint& f : sequence) places.push_back(f.label);
  }
  NewPlaceOptions npo;
  npo.prior_count = cfg.localization.observation.new_place_prior_count;
  npo.evidence_features = cfg.localization.observation.fingerprint_evidence_features;
  npo.min_events_apart = o.min_frames_apart;
  return FitNewPlaceLikelihood(sequence, places, HeldOutFrom(sequence.size(), o.hold_out),
                               cfg.uncertainty, matcher, cfg.map_update.new_node_dissimilarity,
                               npo);
}

// What the fit was made from (the report's "input", the INI's header).
CalibrationInput Describe(const CalibrationRunOptions& o, bool is_fp,
                          const std::vector<Fingerprint>& sequence, const ExperienceOptions& eo) {
  CalibrationInput about;
  about.experience = o.experience;
  about.truth = o.truth;
  if (eo.association == ExperienceOptions::Association::kByLabel) {
    about.association = "label";
  } else {
    // A .fp file's poses are whatever it carries; a rawlog's the truth's, else odometry's.
    about.association = is_fp ? "pose" : !o.truth.empty() ? "pose (truth)" : "pose (odometry)";
    about.same_place_radius = eo.same_place_radius;
  }
  about.fingerprints = sequence.size();
  about.held_out_fraction = o.hold_out;
  about.heading_window_deg = o.heading_window_deg;
  about.date = IsoDateNow();
  return about;
}

// ", recognition matched within +-15 deg of the poses' heading", or "" over all rotations.
std::string KnownHeadingText(const CalibrationInput& about) {
  if (!about.heading_window_deg) return "";
  char text[96];
  std::snprintf(text, sizeof(text), ", recognition matched within +-%g deg of the poses' heading",
                *about.heading_window_deg);
  return text;
}

// The keys the calibrated config replaces, with their values: the likelihood fit's bounds of
// the fitted types, then the recognition fit's keys over them, then the new-place fit's.
std::vector<IniSetting> FittedSettings(const CalibrationRunOptions& o,
                                       const UncertaintyModel& calibrated,
                                       const std::vector<TypeCalibration>& per_type,
                                       const DiscriminativeResult* recognition,
                                       const std::optional<NewPlaceFit>& new_place) {
  std::vector<std::string> keys;
  for (const TypeCalibration& t : per_type) {
    if (!t.fitted) continue;
    const std::string prefix(TypeName(t.type));
    keys.push_back(prefix + "_low_bound");
    keys.push_back(prefix + "_high_bound");
    if (o.fit_min_max) {
      keys.push_back(prefix + "_min");
      keys.push_back(prefix + "_max");
    }
  }
  std::vector<IniSetting> settings = SectionSettings(calibrated, keys);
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
    MapUpdateOptions map_update;
    map_update.new_node_dissimilarity = new_place->after;
    const std::vector<IniSetting> more = SectionSettings(map_update, {"new_node_dissimilarity"});
    settings.insert(settings.end(), more.begin(), more.end());
  }
  return settings;
}

// The uncertainty model of the calibrated config: the base's with the settings of its section.
UncertaintyModel WrittenModel(const UncertaintyModel& base,
                              const std::vector<IniSetting>& settings) {
  std::string text = std::string("[") + UncertaintyModel::kSection + "]\n";
  for (const IniSetting& k : settings) {
    if (k.section == UncertaintyModel::kSection) text += k.key + " = " + k.value + "\n";
  }
  mrpt::config::CConfigFileMemory ini(text);
  UncertaintyModel written = base;
  written.loadFromConfigFile(ini, UncertaintyModel::kSection);
  return written;
}

// The base config (base_config, else the commented defaults) with only the fitted keys
// replaced, under a header that says what fitted them from what.
std::string CalibratedConfig(const CalibrationRunOptions& o,
                             const std::vector<IniSetting>& settings,
                             const CalibrationInput& about) {
  std::string fitted;
  for (const IniSetting& k : settings) {
    fitted += (fitted.empty() ? "" : ", ") + ("[" + k.section + "] " + k.key);
  }
  const std::vector<std::string> header = {
      "fp-calibrate, " + about.date + ": fitted from experience " + about.experience +
          (about.truth.empty() ? "" : " with truth " + about.truth) + ", passes associated by " +
          about.association + KnownHeadingText(about),
      "base: " +
          (o.base_config.empty() ? "the defaults (apps/topo-slam/topo-slam.ini)" : o.base_config),
      "fitted: " + (fitted.empty() ? "nothing (every type kept its base)" : fitted)};
  return IniCommentBlock(header) + "\n" + ConfigWithSettings(o.base_config, settings);
}

}  // namespace

void CheckCalibrationRunOptions(const CalibrationRunOptions& o) {
  if (IsFingerprintFile(o.experience) && !o.truth.empty()) {
    throw Error("--truth: only with a rawlog input");
  }
  if (o.fit != "likelihood" && o.fit != "recognition" && o.fit != "both") {
    throw Error("--fit: '" + o.fit + "' is none of likelihood, recognition, both");
  }
  if (!(o.hold_out >= 0.0 && o.hold_out <= 0.9)) {
    throw Error("--hold-out: " + std::to_string(o.hold_out) + " is not in [0, 0.9]");
  }
}

CalibrationRunResult RunCalibration(const CalibrationRunOptions& o,
                                    const std::function<void(const std::string&)>& log) {
  CheckCalibrationRunOptions(o);
  const bool is_fp = IsFingerprintFile(o.experience);
  std::optional<double> heading_window;
  if (o.heading_window_deg) heading_window = *o.heading_window_deg * M_PI / 180.0;
  const Config cfg = LoadConfig(o.base_config);
  const ExperienceOptions eo = Association(o, is_fp);
  std::vector<Fingerprint> sequence;
  if (is_fp) {
    sequence = ReadFingerprintFile(o.experience);
  } else {
    ExtractionStats stats;
    // Without truth, the passes are told apart by the drive estimate topo-slam uses.
    sequence = ExtractFromRawlog(o.experience, o.truth, cfg, stats, {}, nullptr,
                                 OdometrySource::kScanMatched);
  }
  if (heading_window && *heading_window < M_PI) {
    for (const Fingerprint& f : sequence) {
      if (f.size() > kMaxHeadingWindowFeatures) {
        throw Error(o.experience + ": fingerprint '" + f.id + "' has " + std::to_string(f.size()) +
                    " features; --heading-window matches at most " +
                    std::to_string(kMaxHeadingWindowFeatures) +
                    " (each rotation's alignment is traced: the work grows as the cube)");
      }
    }
  }
  CalibrationRunResult result;
  try {
    result.samples = CollectExperience(sequence, eo, cfg.matching);
  } catch (const Error& e) {
    throw Error(o.experience + ": " + e.what());  // the experience's own problem: name it
  }
  log(std::to_string(sequence.size()) + " fingerprints, " + std::to_string(result.samples.size()) +
      " re-observation samples");
  if (result.samples.empty()) {
    throw Error(o.experience + ": no place is passed twice (check --associate), nothing to fit");
  }
  std::vector<ReobservationSample> fit, held_out;
  HoldOut(result.samples, o.hold_out, fit, held_out);
  log(std::to_string(fit.size()) + " samples fitted, " + std::to_string(held_out.size()) +
      " held out");
  CalibrationOptions co;
  co.fit_min_max = o.fit_min_max;
  const UncertaintyModel calibrated = Calibrate(fit, cfg.uncertainty, co, &result.per_type);
  ScoreHeldOut(held_out, result.per_type);
  const CalibrationInput about = Describe(o, is_fp, sequence, eo);
  std::optional<DiscriminativeResult> recognition;
  std::optional<NewPlaceFit> new_place;
  // What the matcher is given: the recognition fit only when it recognises more held-out queries
  // than the base (MostRecognising); else the base, and then not the likelihood fit's bounds
  // either: fitted to predict re-observations, not to recognise places, they can recognise fewer
  // than the base when given to the matcher alone
  // (docs/design.md "Keeping a fit only when it recognises more"; docs/results.md "Calibration").
  std::vector<RecognitionCandidate> candidates;
  std::size_t kept = 0;
  if (o.fit != "likelihood") {
    const RecognitionPlaces places = PlacesOf(o, sequence, eo);
    DiscriminativeOptions dopt;
    dopt.max_iterations = o.iterations;
    dopt.heading_window = heading_window;
    recognition = FitDiscriminatively(sequence, places.of, places.held_out_from, cfg.uncertainty,
                                      {cfg.uncertainty, cfg.matching}, dopt);
    log("recognition: " + recognition->message);
    const MatchingParameters base{cfg.uncertainty, cfg.matching};
    std::size_t judged_from = places.held_out_from;
    const auto held_out_score = [&](const MatchingParameters& m) {
      return ScoreRecognition(sequence, places.of, judged_from, sequence.size(), cfg.uncertainty, m,
                              heading_window);
    };
    candidates.push_back({"base", base, held_out_score(base)});
    // Without held-out revisits (--hold-out 0, a short drive) the fitted ones judge, as they do
    // the fit's early stopping.
    if (candidates[0].held_out.queries == 0) {
      judged_from = 0;
      candidates[0].held_out = held_out_score(base);
      log("no held-out revisit: the matcher is chosen on the fitted ones");
    }
    if (recognition->fitted) {
      candidates.push_back(
          {"recognition fit", recognition->after, held_out_score(recognition->after)});
    }
    kept = MostRecognising(candidates);
    log("the matcher is given the " + candidates[kept].name);
    new_place = FitNewPlace(o, sequence, cfg, candidates[kept].parameters);
    log("new place: " + new_place->message);
  }
  // The likelihood fit's keys: with --fit likelihood, and with --fit both under the kept
  // recognition fit's (the keys that fit does not move keep them).
  const bool recognition_kept = !candidates.empty() && kept > 0;
  const bool likelihood_keys = candidates.empty() || (recognition_kept && o.fit == "both");
  const DiscriminativeResult* recognition_keys = recognition_kept ? &*recognition : nullptr;
  const std::vector<TypeCalibration> no_types;
  const std::vector<IniSetting> settings = FittedSettings(
      o, calibrated, likelihood_keys ? result.per_type : no_types, recognition_keys, new_place);
  result.config = CalibratedConfig(o, settings, about);
  result.fits.written = WrittenModel(cfg.uncertainty, settings);
  if (recognition && recognition->fitted) result.fits.recognition = recognition->after.uncertainty;
  result.text = FormatCalibrationText(result.per_type);
  if (recognition) result.text += FormatRecognitionText(*recognition);
  if (!candidates.empty()) result.text += FormatMatcherChoiceText(candidates, kept);
  if (new_place) result.text += FormatNewPlaceText(*new_place);
  result.json = FormatCalibrationJson(result.per_type, about, recognition ? &*recognition : nullptr,
                                      new_place ? &*new_place : nullptr,
                                      candidates.empty() ? nullptr : &candidates, kept);
  return result;
}

}  // namespace fp
