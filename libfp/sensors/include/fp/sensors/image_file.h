// Reading an image file strictly, for photos (fp-extract --images) and floor plans
// (fp-simulate). cv::imread turns a truncated or corrupt JPEG into a half-grey image with only a
// warning of libjpeg's on stderr, and decodes any size it is given (a 32000x16000 JPEG is 1.5 GB
// before anything can refuse it). Here a JPEG is decoded with libjpeg directly, its warnings
// ("premature end of data", "corrupt JPEG data") being errors, a PNG is checked whole by libpng
// (whose errors OpenCV would let it print to stderr), and the pixel count of a JPEG or PNG is
// checked against a cap from its header, before decoding.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

namespace fp {

/// The largest photo read (pixels): 8192x8192, or 11585x5792 for a 2:1 panorama; a panorama is
/// resampled to its configured size, so more pixels only cost memory (about 30 bytes a pixel).
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 26;

/// Reads `path` as 8-bit BGR (colour) or as the file's own channels (`unchanged`, as
/// cv::IMREAD_UNCHANGED). Throws fp::Error "PATH: WHAT not found", "PATH: corrupt or truncated
/// JPEG (REASON)" (or PNG), "PATH: WHAT is too large: WxH pixels (at most N)" or "PATH: WHAT is not
/// a readable image"; `what` names the image ("image file", "floor plan").
cv::Mat ReadImageFile(const std::string& path, const std::string& what,
                      std::int64_t max_pixels = kMaxImagePixels, bool unchanged = false);

/// For an image another library decodes (MRPT's externally stored images): throws the same
/// errors as ReadImageFile when the JPEG or PNG at `path` is corrupt or has more than
/// `max_pixels` pixels, from its header, before any pixel is decoded. Other formats pass.
void CheckImageFilePixels(const std::string& path, const std::string& what,
                          std::int64_t max_pixels = kMaxImagePixels);

}  // namespace fp
