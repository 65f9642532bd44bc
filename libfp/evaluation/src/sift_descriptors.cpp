#include "fp/evaluation/sift_descriptors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/gzip_bytes.h"
#include "fp/evaluation/place_descriptor.h"
#include "fp/sensors/panorama.h"

namespace fp {
namespace {
constexpr int kSiftSize = 128;
}  // namespace

cv::Mat SiftDescriptors(const Panorama& panorama, const SiftOptions& options) {
  if (panorama.image.empty()) throw Error("SIFT: empty panorama");
  const int rows = panorama.image.rows;
  const int top = static_cast<int>(std::clamp(
      std::floor(panorama.ElevationToRow(options.high_deg * M_PI / 180.0)), 0.0, double(rows)));
  const int bottom = static_cast<int>(std::clamp(
      std::ceil(panorama.ElevationToRow(options.low_deg * M_PI / 180.0)), 0.0, double(rows)));
  if (bottom - top < 16) throw Error("SIFT: the elevation range is not in the image");
  cv::Mat grey;
  cv::cvtColor(panorama.image.rowRange(top, bottom), grey, cv::COLOR_BGR2GRAY);
  if (options.work_width > 0 && grey.cols > options.work_width) {
    const double scale = static_cast<double>(options.work_width) / grey.cols;
    const int rows = std::max(16, static_cast<int>(std::lround(grey.rows * scale)));
    cv::Mat small;
    cv::resize(grey, small, cv::Size(options.work_width, rows), 0, 0, cv::INTER_AREA);
    grey = small;
  }
  const cv::Ptr<cv::SIFT> sift = cv::SIFT::create(options.max_features, 3, 0.04, 10, 1.6, CV_8U);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  sift->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
  if (descriptors.empty()) return cv::Mat(0, kSiftSize, CV_8U);
  return descriptors;
}

std::string SiftFileFor(const std::string& desc_path) {
  return desc_path + ".sift.yml.gz";
}

std::string FormatSiftFile(const std::vector<PlaceDescriptor>& descriptors) {
  std::string yaml;
  try {
    // FileStorage in memory writes no gzip: the bytes are compressed here, as its ".yml.gz" does.
    cv::FileStorage fs(".yml",
                       cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::BASE64);
    fs << "format"
       << "fp-sift v1";
    fs << "places"
       << "[";
    for (const PlaceDescriptor& d : descriptors) {
      if (d.sift.empty()) continue;
      fs << "{"
         << "id" << d.id << "sift" << d.sift << "}";
    }
    fs << "]";
    yaml = fs.releaseAndGetString();
  } catch (const cv::Exception& e) {
    throw Error(std::string("SIFT file: cannot format the descriptors (") + e.what() + ")");
  }
  return GzipBytes(yaml, 6);
}

void WriteSiftFile(const std::string& path, const std::vector<PlaceDescriptor>& descriptors) {
  WriteFileAtomically(path, FormatSiftFile(descriptors));
}

std::map<std::string, cv::Mat> ReadSiftFile(const std::string& path) {
  std::map<std::string, cv::Mat> out;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw Error(path + ": cannot open the SIFT file");
    if (static_cast<std::string>(fs["format"]) != "fp-sift v1")
      throw Error(path + ": not an fp-sift v1 file");
    for (const cv::FileNode& place : fs["places"]) {
      const std::string id = place["id"];
      cv::Mat m;
      place["sift"] >> m;
      if (id.empty()) throw Error(path + ": a place without an id");
      if (m.type() != CV_8U || m.cols != kSiftSize)
        throw Error(path + ": place '" + id + "': not N × 128 8-bit SIFT descriptors");
      out[id] = m;
    }
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot read the SIFT file (" + e.what() + ")");
  }
  return out;
}

}  // namespace fp
