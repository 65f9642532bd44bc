// What the peer baselines know of a place, so that fp-eval can score them in the same harness
// as the fingerprint matchers (and never mixed with them):
//  - colour: the rotation-invariant hue–saturation histogram of the panorama (Ulrich &
//    Nourbakhsh, ICRA 2000; appearance_histogram.h), the camera baseline;
//  - range: the rotation-invariant histogram of the lasers' ranges around the robot
//    (`range_bins` bins over [0, range_max] m, normalised), the laser baseline — what a
//    user would try before fingerprints: the room's size and shape without any order;
//  - fourier: the Fourier signature of the panorama (Menegatti et al. 2004;
//    fourier_signature.h), rotation invariant with a heading from its phases;
//  - sift: the SIFT descriptors of the panorama for the bag-of-words baseline (bag_of_words.h),
//    not in the .desc file but in its sidecar (sift_descriptors.h).
// Descriptor files (.desc): one line per place, `id=… label=… colour=v,v,… range=v,v,…
// [fourier=v,v,…]` (any list may be empty; `fourier` is optional, written only when there is a
// camera image: files without it read), ids as in the fingerprint file they go with.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "fp/model/fingerprint.h"
#include "fp/sensors/place_extractor.h"
#include "fp/sensors/rawlog_io.h"

namespace fp {

struct Panorama;

struct PlaceDescriptor {
  std::string id;
  std::string label;
  std::vector<float> colour;   ///< H×S histogram, sum 1; empty without camera
  std::vector<float> range;    ///< range histogram, sum 1; empty without laser returns
  std::vector<float> fourier;  ///< Fourier signature (kFourierCoefficients per band); empty
                               ///< without camera
  cv::Mat sift;  ///< SIFT descriptors (N × 128, CV_8U); empty without camera; sidecar file
};

/// The coefficients per band the .desc files store (FourierSignatureOptions' default).
inline constexpr int kFourierCoefficients = 16;

inline constexpr int kRangeBins = 32;
inline constexpr double kRangeMax = 8.0;

/// The descriptors of one frame: colour from its first camera image (when the options use the
/// camera), range from all its scans (when it uses the laser). `source` names the rawlog in
/// errors.
PlaceDescriptor DescribeFrame(const SensorFrame& frame, const PlaceExtractorOptions& options,
                              const std::string& source);

/// The colour descriptor of a panorama (photos).
std::vector<float> ColourDescriptor(const Panorama& panorama);

/// The camera descriptors of a panorama (colour, fourier, sift) filled into `d`.
void DescribePanorama(const Panorama& panorama, PlaceDescriptor& d);

/// χ² distance (symmetric, cv::HISTCMP_CHISQR_ALT) between two histograms of equal size;
/// +inf when either is empty (no information: ranked last).
double DescriptorDistance(const std::vector<float>& a, const std::vector<float>& b);

std::string FormatDescriptorFile(const std::vector<PlaceDescriptor>& descriptors);
/// Reads a .desc file; throws fp::Error "file:line: reason" for a malformed line.
std::vector<PlaceDescriptor> ReadDescriptorFile(const std::string& path);

enum class DescriptorKind { kColour, kRange, kFourier };
/// The descriptor of each fingerprint (matched by id), of the given kind. Throws fp::Error
/// "FILE: no descriptor for fingerprint id 'ID'" when one is missing from `all` (read from
/// `file`).
std::vector<std::vector<float>> DescriptorsOf(const std::vector<PlaceDescriptor>& all,
                                              const std::vector<Fingerprint>& fingerprints,
                                              const std::string& file, DescriptorKind kind);

}  // namespace fp
