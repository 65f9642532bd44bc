#include "fp/pipeline/colour_weight_run.h"

#include <cstdio>
#include <ctime>
#include <map>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/json_writer.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/evaluation/rankers.h"
#include "fp/evaluation/recommended_recogniser.h"
#include "fp/matching/matcher.h"
#include "fp/model/fingerprint_io.h"
#include "fp/pipeline/config.h"
#include "fp/pipeline/extraction_run.h"
#include "fp/sensors/image_list.h"

namespace fp {
namespace {

// Now as ISO 8601 in UTC, for the INI's header.
std::string IsoDateNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

std::string Percent(double share) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f %%", 100.0 * share);
  return text;
}

std::string Weight(double w) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", w);
  return text;
}

// Before the photos are read: input none of whose places has two entries cannot be fitted on.
void CheckSomePlaceRepeats(const std::vector<std::string>& labels, const std::string& file) {
  std::map<std::string, int> count;
  for (const std::string& label : labels) {
    if (!label.empty() && ++count[label] == 2) return;
  }
  throw Error(file +
              ": no place (label) has two entries, so none can be recognised: nothing to fit the "
              "colour weight on");
}

// `entries`: what the fit's items are ("photos", "fingerprints").
std::string FitText(const ColourWeightFit& fit, double before, const std::string& entries) {
  std::string out = "colour weight of the recommended recogniser (" +
                    std::string(kFusedWithColour) + "), fitted on " + std::to_string(fit.photos) +
                    " " + entries + " of " + std::to_string(fit.places) + " places, " +
                    std::to_string(fit.queries) +
                    " of them queries (each held out in turn):\n"
                    "  weight  first-per-label (expected)  leave-one-out\n";
  for (std::size_t i = 0; i < fit.candidates.size(); ++i) {
    const ColourWeightCandidate& c = fit.candidates[i];
    char line[128];
    std::snprintf(line, sizeof(line), "    %4.2f  %26s  %13s%s\n", c.weight,
                  Percent(c.first_per_label).c_str(), Percent(c.leave_one_out).c_str(),
                  i == fit.kept ? "  kept" : "");
    out += line;
  }
  out += "  [matching] colour_weight = " + Weight(fit.weight()) + " (base " + Weight(before) + ")" +
         (fit.weight() == 0.0 ? ": the fingerprint alone, colour does not help here" : "") + "\n";
  if (fit.cross_validated_queries > 0) {
    out += "  cross-validated (each query's weight fitted without it, " +
           std::to_string(fit.cross_validated_queries) + " queries): first-per-label (expected) " +
           Percent(fit.cross_validated_first_per_label) + ", leave-one-out " +
           Percent(fit.cross_validated_leave_one_out) + ", weights " +
           Weight(fit.cross_validated_weight_min) + " to " +
           Weight(fit.cross_validated_weight_max) + "\n";
  }
  return out;
}

std::string FitJson(const ColourWeightFit& fit, const ColourWeightRunOptions& o,
                    const std::string& date, double before) {
  JsonWriter w;
  w.BeginObject();
  w.Key("input").BeginObject();
  if (!o.images.empty()) {
    w.Key("images").String(o.images);
  } else {
    w.Key("fingerprints").String(o.fingerprints);
    w.Key("descriptors").String(o.descriptors);
  }
  w.Key("base").String(o.base_config);
  w.Key("labelled").Integer(static_cast<long long>(fit.photos));
  w.Key("places").Integer(static_cast<long long>(fit.places));
  w.Key("queries").Integer(static_cast<long long>(fit.queries));
  w.Key("date").String(date);
  w.EndObject();
  w.Key("colour_weight").BeginObject();
  w.Key("before").Number(before);
  w.Key("after").Number(fit.weight());
  w.Key("candidates").BeginArray();
  for (const ColourWeightCandidate& c : fit.candidates) {
    w.BeginObject();
    w.Key("weight").Number(c.weight);
    w.Key("first_per_label").Number(c.first_per_label);
    w.Key("leave_one_out").Number(c.leave_one_out);
    w.EndObject();
  }
  w.EndArray();
  w.Key("cross_validated").BeginObject();
  w.Key("queries").Integer(static_cast<long long>(fit.cross_validated_queries));
  w.Key("first_per_label").Number(fit.cross_validated_first_per_label);
  w.Key("leave_one_out").Number(fit.cross_validated_leave_one_out);
  w.Key("weight_min").Number(fit.cross_validated_weight_min);
  w.Key("weight_max").Number(fit.cross_validated_weight_max);
  w.EndObject();
  w.EndObject();
  w.EndObject();
  return w.str();
}

}  // namespace

ColourWeightRunResult RunColourWeightCalibration(
    const ColourWeightRunOptions& o, const std::function<void(const std::string&)>& log) {
  const bool photos = !o.images.empty();
  if (photos == !o.fingerprints.empty() || o.fingerprints.empty() != o.descriptors.empty()) {
    throw Error("colour weight calibration: either photos, or fingerprints and their descriptors");
  }
  // Photos as fp-extract --images extracts them: the photos' profile under the base's keys.
  const Config cfg = LoadConfigOver(o.base_config, photos ? PhotosProfile() : Config());
  std::vector<Fingerprint> places;
  std::vector<std::vector<float>> colour_of;
  if (photos) {
    std::vector<std::string> labels;
    for (const ImageListEntry& e : ReadImageList(o.images)) labels.push_back(e.label);
    CheckSomePlaceRepeats(labels, o.images);
    ExtractionStats stats;
    std::vector<PlaceDescriptor> descriptors;
    places = ExtractFromImageList(o.images, cfg, stats, {}, &descriptors);
    for (const PlaceDescriptor& d : descriptors) colour_of.push_back(d.colour);
    log(std::to_string(places.size()) + " photos extracted");
  } else {
    places = ReadFingerprintFile(o.fingerprints);
    std::vector<std::string> labels;
    for (const Fingerprint& f : places) labels.push_back(f.label);
    CheckSomePlaceRepeats(labels, o.fingerprints);
    colour_of = DescriptorsOf(ReadDescriptorFile(o.descriptors), places, o.descriptors,
                              DescriptorKind::kColour);
    for (std::size_t i = 0; i < places.size(); ++i) {
      if (colour_of[i].empty()) {
        throw Error(o.descriptors + ": fingerprint '" + places[i].id +
                    "' has no colour histogram (no camera): the colour weight needs one");
      }
    }
  }
  // Every place against every other: the alignment with uncertainty's costs and the colour
  // histogram's χ², the two terms of the fused recogniser.
  const auto matcher = MakeMatcher(MatcherKind::kGlobalAlignmentWithUncertainty, cfg.matching);
  const Ranker ranker = MatcherRanker(*matcher, places, places);
  std::vector<std::vector<double>> order, colour;
  std::vector<std::string> labels;
  for (std::size_t q = 0; q < places.size(); ++q) {
    order.push_back(ranker(q).costs);
    std::vector<double> row;
    for (const std::vector<float>& r : colour_of)
      row.push_back(DescriptorDistance(r, colour_of[q]));
    colour.push_back(std::move(row));
    labels.push_back(places[q].label);
  }
  log("every pair matched");
  ColourWeightRunResult result;
  result.fit = FitColourWeight(order, colour, labels);
  const double before = cfg.matching.colour_weight;
  CostOptions fitted = cfg.matching;
  fitted.colour_weight = result.fit.weight();
  const std::string date = IsoDateNow();
  const std::string from = photos ? "the labelled photos of " + o.images
                                  : "the labelled fingerprints of " + o.fingerprints +
                                        " with the descriptors of " + o.descriptors;
  const std::string default_base = photos ? "the photos' profile (apps/fp-extract/photos.ini)"
                                          : "the defaults (apps/topo-slam/topo-slam.ini)";
  const std::vector<std::string> header = {
      "fp-calibrate, " + date + ": [matching] colour_weight fitted on " + from +
          ", each held out in turn",
      "base: " + (o.base_config.empty() ? default_base : o.base_config),
      "fitted: [matching] colour_weight"};
  const std::string base_text = !o.base_config.empty() ? ReadWholeFile(o.base_config)
                                : photos               ? PhotosProfileText()
                                                       : DefaultConfigText();
  result.config = IniCommentBlock(header) + "\n" +
                  ApplyIniSettings(base_text, SectionSettings(fitted, {"colour_weight"}));
  result.text = FitText(result.fit, before, photos ? "photos" : "fingerprints");
  result.json = FitJson(result.fit, o, date, before);
  return result;
}

}  // namespace fp
