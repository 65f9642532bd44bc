#include "fp/evaluation/place_descriptor.h"

#include <mrpt/obs/CObservationImage.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "fp/common/error.h"
#include "fp/common/line_reader.h"
#include "fp/evaluation/appearance_histogram.h"
#include "fp/evaluation/fourier_signature.h"
#include "fp/evaluation/sift_descriptors.h"
#include "fp/sensors/laser_features.h"
#include "fp/sensors/panorama.h"

namespace fp {
namespace {

std::vector<float> Flatten(const cv::Mat& hist) {
  cv::Mat f;
  hist.convertTo(f, CV_32F);
  return std::vector<float>(f.begin<float>(), f.end<float>());
}

void AppendList(std::string& out, const std::vector<float>& v) {
  char buf[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out.push_back(',');
    const auto r = std::to_chars(buf, buf + sizeof(buf), v[i]);
    out.append(buf, r.ptr);
  }
}

}  // namespace

std::vector<float> ColourDescriptor(const Panorama& panorama) {
  return Flatten(AppearanceHistogram(panorama.image));
}

void DescribePanorama(const Panorama& panorama, PlaceDescriptor& d) {
  d.colour = ColourDescriptor(panorama);
  FourierSignatureOptions fourier;
  fourier.coefficients = kFourierCoefficients;
  d.fourier = FourierSignature(panorama, fourier);
  d.sift = SiftDescriptors(panorama);
}

PlaceDescriptor DescribeFrame(const SensorFrame& frame, const PlaceExtractorOptions& options,
                              const std::string& source) {
  PlaceDescriptor d;
  d.id = std::to_string(frame.index);
  if (options.extract.use_camera && !frame.images.empty()) {
    const std::string where = source + ": frame " + std::to_string(frame.index) + " image 0";
    DescribePanorama(PanoramaFromObservation(*frame.images[0], options.panorama, where), d);
  }
  if (options.extract.use_laser) {
    std::vector<float> h(kRangeBins, 0.0f);
    double n = 0;
    for (const LaserPoint& p : MergeScans(frame.scans, options.laser)) {
      const int bin = static_cast<int>(p.range / kRangeMax * kRangeBins);
      if (bin < 0 || bin >= kRangeBins) continue;
      h[static_cast<std::size_t>(bin)] += 1.0f;
      ++n;
    }
    if (n > 0) {
      for (float& x : h) x = static_cast<float>(x / n);
      d.range = std::move(h);
    }
  }
  return d;
}

double DescriptorDistance(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  if (a.size() != b.size()) throw Error("descriptor sizes differ");
  const cv::Mat ma(1, static_cast<int>(a.size()), CV_32F, const_cast<float*>(a.data()));
  const cv::Mat mb(1, static_cast<int>(b.size()), CV_32F, const_cast<float*>(b.data()));
  return cv::compareHist(ma, mb, cv::HISTCMP_CHISQR_ALT);
}

std::string FormatDescriptorFile(const std::vector<PlaceDescriptor>& ds) {
  std::string out = "# place descriptors v1 (peer baselines): id label colour range [fourier]\n";
  for (const PlaceDescriptor& d : ds) {
    out += "id=" + d.id + " label=" + (d.label.empty() ? "-" : d.label) + " colour=";
    AppendList(out, d.colour);
    out += " range=";
    AppendList(out, d.range);
    if (!d.fourier.empty()) {
      out += " fourier=";
      AppendList(out, d.fourier);
    }
    out += "\n";
  }
  return out;
}

std::vector<PlaceDescriptor> ReadDescriptorFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open descriptor file");
  std::vector<PlaceDescriptor> out;
  std::string line;
  ContentLineReader lines(in, path);
  while (lines.Next(line)) {
    const std::size_t number = lines.number();
    std::istringstream ss(line);
    std::string token;
    PlaceDescriptor d;
    while (ss >> token) {
      const auto eq = token.find('=');
      if (eq == std::string::npos) throw ParseError(path, number, "expected key=value");
      const std::string key = token.substr(0, eq), value = token.substr(eq + 1);
      const auto parse_list = [&](std::vector<float>& v) {
        std::size_t start = 0;
        while (start < value.size()) {
          const auto comma = value.find(',', start);
          const std::string item =
              value.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
          float x = 0;
          const auto r = std::from_chars(item.data(), item.data() + item.size(), x);
          if (item.empty() || r.ec != std::errc() || r.ptr != item.data() + item.size() ||
              !std::isfinite(x)) {
            throw ParseError(path, number, "'" + key + "': '" + item + "' is not a number");
          }
          v.push_back(x);
          if (comma == std::string::npos) break;
          start = comma + 1;
        }
      };
      if (key == "id") {
        d.id = value;
      } else if (key == "label") {
        d.label = value == "-" ? "" : value;
      } else if (key == "colour") {
        parse_list(d.colour);
      } else if (key == "range") {
        parse_list(d.range);
      } else if (key == "fourier") {
        parse_list(d.fourier);
        if (d.fourier.size() % (2 * kFourierCoefficients) != 0)
          throw ParseError(path, number,
                           "'fourier': " + std::to_string(d.fourier.size()) +
                               " values are not bands of " + std::to_string(kFourierCoefficients) +
                               " complex coefficients");
      } else {
        throw ParseError(path, number, "unknown field '" + key + "'");
      }
    }
    if (d.id.empty()) throw ParseError(path, number, "missing field 'id'");
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<std::vector<float>> DescriptorsOf(const std::vector<PlaceDescriptor>& all,
                                              const std::vector<Fingerprint>& fingerprints,
                                              const std::string& file, DescriptorKind kind) {
  std::map<std::string, const PlaceDescriptor*> by_id;
  for (const auto& d : all) by_id[d.id] = &d;
  std::vector<std::vector<float>> out;
  for (const auto& f : fingerprints) {
    const auto it = by_id.find(f.id);
    if (it == by_id.end()) throw Error(file + ": no descriptor for fingerprint id '" + f.id + "'");
    const PlaceDescriptor& d = *it->second;
    out.push_back(kind == DescriptorKind::kColour  ? d.colour
                  : kind == DescriptorKind::kRange ? d.range
                                                   : d.fourier);
  }
  return out;
}

}  // namespace fp
