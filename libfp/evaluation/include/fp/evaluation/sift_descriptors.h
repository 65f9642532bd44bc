// What the bag-of-words baseline (bag_of_words.h) knows of a panorama: its SIFT descriptors
// (Lowe 2004; cv::SIFT of OpenCV's features2d), kept raw because the vocabulary is trained at
// evaluation time on the references only (for leave-one-out: on all places but the query).
// They are too many for the text .desc file, so fp-extract --descriptors OUT.desc writes them
// beside it to OUT.desc.sift.yml.gz (SiftFileFor), an OpenCV FileStorage file (gzip, base64
// matrices): one CV_8U matrix (N × 128) per place id.
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fp {

struct Panorama;
struct PlaceDescriptor;

/// The defaults are the best of a few tried on real photos (apps/fp-eval/README.md).
struct SiftOptions {
  int max_features = 1000;  ///< the strongest keypoints kept (cv::SIFT nfeatures)
  double low_deg = -90.0;   ///< elevation range searched (degrees, up > 0), clipped to the image
  double high_deg = 90.0;
  /// Width the image is shrunk to before SIFT (INTER_AREA; never enlarged; 0: as it comes).
  /// SIFT's time and memory grow with the pixels (its first octave doubles the image), and the
  /// strongest `max_features` keypoints of a larger image are finer-scale ones, other words for the
  /// same room (docs/results.md "Bag of words"). 1024 is the real 360° photos' own width, so they
  /// are not shrunk; the fingerprint's extractor shrinks too (`[camera] work_width`).
  int work_width = 1024;
};

/// The SIFT descriptors (N × 128, CV_8U) of the panorama's grey image within the elevation
/// range, at most `work_width` columns wide. Throws fp::Error for an empty panorama or an empty
/// range.
cv::Mat SiftDescriptors(const Panorama& panorama, const SiftOptions& options = {});

/// The sidecar file of a .desc file: `desc_path` + ".sift.yml.gz".
std::string SiftFileFor(const std::string& desc_path);

/// The bytes of a sidecar file (gzip-compressed YAML) of the `sift` matrices of the
/// descriptors (places without any are left out), made in memory so that a caller writes them
/// with the checked writers of atomic_file.h (OpenCV's own file writer reports no failed write).
std::string FormatSiftFile(const std::vector<PlaceDescriptor>& descriptors);

/// Writes FormatSiftFile to `path` atomically (temp file + rename). Throws fp::Error naming the
/// path when the write fails.
void WriteSiftFile(const std::string& path, const std::vector<PlaceDescriptor>& descriptors);

/// Reads a sidecar file: place id → descriptors. Throws fp::Error naming the file when it
/// cannot be read or a matrix is not N × 128 CV_8U.
std::map<std::string, cv::Mat> ReadSiftFile(const std::string& path);

}  // namespace fp
