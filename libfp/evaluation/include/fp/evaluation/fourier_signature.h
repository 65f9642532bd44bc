// The Fourier-signature baseline (Menegatti, Maeda & Ishiguro, "Image-based memory for robot
// navigation using properties of omnidirectional images", RAS 2004): the unwrapped panorama in
// grey, cut into a few horizontal bands of elevation; each band, averaged over its rows and
// sampled in bearing order, is a periodic 1-D signal of the azimuth whose DFT (cv::dft) turns
// a rotation of the robot into a phase shift. So:
//  - the magnitudes of the first K coefficients are rotation invariant: the descriptor, compared
//    by the L1 distance (the paper's dissimilarity, DC term included, nothing normalised);
//  - the phases give the heading between two panoramas of one place: the rotation θ that best
//    aligns the first K harmonics of all bands (maximum of Σ Re(Q_k R̄_k e^{−ikθ})), so the
//    baseline fills the heading column as the matchers do.
// Stored (fp-extract --descriptors, `fourier=` in the .desc) as the complex coefficients
// 0..K−1 of every band, interleaved re,im, band after band; sampled in bearing order
// (PanoramaGeometry), so the heading needs no camera geometry.
#pragma once

#include <vector>

namespace fp {

struct Panorama;

/// The defaults are the best of a few tried on real photos (apps/fp-eval/README.md): the whole
/// panorama in 8 bands, 16 coefficients each.
struct FourierSignatureOptions {
  int bands = 8;
  int coefficients = 16;   ///< K, the DC term included
  double low_deg = -90.0;  ///< elevation range of the bands (degrees, up > 0), clipped to the
  double high_deg = 90.0;  ///< image
};

/// The signature: bands × coefficients complex numbers, interleaved re,im (size 2·B·K), of the
/// grey levels scaled to [0, 1]. Throws fp::Error for invalid options or an elevation range
/// outside the image.
std::vector<float> FourierSignature(const Panorama& panorama,
                                    const FourierSignatureOptions& options = {});

/// L1 distance between the magnitudes of two signatures (`stored_coefficients` per band), over
/// their first `coefficients` coefficients per band, DC included (all stored ones when 0); +inf
/// when either is empty. Throws fp::Error when their sizes differ.
double FourierSignatureDistance(const std::vector<float>& a, const std::vector<float>& b,
                                int stored_coefficients, int coefficients = 0);

/// The robot's heading at `query` relative to `reference` (radians, (−π, π]; query phi −
/// reference phi) from the phases of the first `coefficients` harmonics (all stored ones when
/// 0). Throws fp::Error when the sizes differ or either is empty.
double FourierSignatureHeading(const std::vector<float>& query, const std::vector<float>& reference,
                               int stored_coefficients, int coefficients = 0);

}  // namespace fp
