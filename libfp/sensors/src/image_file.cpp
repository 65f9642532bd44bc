#include "fp/sensors/image_file.h"

#include <jpeglib.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/input_file.h"

namespace fp {
namespace {

// libjpeg reports errors by calling error_exit, which must not return: it jumps back here. No
// C++ object with a destructor lives in the functions that call setjmp (a longjmp would skip it).
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void JpegErrorExit(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}

// Level -1 is a warning: corrupt or missing data that libjpeg would paper over with grey.
void JpegMessage(j_common_ptr cinfo, int level) {
  if (level == -1) JpegErrorExit(cinfo);
}

struct JpegSize {
  int width = 0, height = 0;
};

// The image's size from its header; false (and `message`) when the header is corrupt.
bool ReadJpegSize(const unsigned char* data, unsigned long size, JpegSize& out, char* message) {
  jpeg_decompress_struct cinfo;
  JpegError err;
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = JpegErrorExit;
  err.mgr.emit_message = JpegMessage;
  if (setjmp(err.jump)) {
    std::snprintf(message, JMSG_LENGTH_MAX, "%s", err.message);
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, size);
  jpeg_read_header(&cinfo, TRUE);
  out.width = static_cast<int>(cinfo.image_width);
  out.height = static_cast<int>(cinfo.image_height);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

// Decodes into `bgr` (width * height * 3 bytes, allocated by the caller); false (and `message`)
// on any error or warning.
bool DecodeJpeg(const unsigned char* data, unsigned long size, unsigned char* bgr, int width,
                int height, char* message) {
  jpeg_decompress_struct cinfo;
  JpegError err;
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = JpegErrorExit;
  err.mgr.emit_message = JpegMessage;
  if (setjmp(err.jump)) {
    std::snprintf(message, JMSG_LENGTH_MAX, "%s", err.message);
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, size);
  jpeg_read_header(&cinfo, TRUE);
  cinfo.out_color_space = JCS_EXT_BGR;  // libjpeg-turbo: OpenCV's channel order
  jpeg_start_decompress(&cinfo);
  if (static_cast<int>(cinfo.output_width) != width ||
      static_cast<int>(cinfo.output_height) != height || cinfo.output_components != 3) {
    std::snprintf(message, JMSG_LENGTH_MAX, "unexpected output size");
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = bgr + static_cast<std::size_t>(cinfo.output_scanline) * width * 3;
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

void CheckPixels(const std::string& path, const std::string& what, std::int64_t width,
                 std::int64_t height, std::int64_t max_pixels) {
  if (width * height > max_pixels) {
    throw Error(path + ": " + what + " is too large: " + std::to_string(width) + "x" +
                std::to_string(height) + " pixels (at most " + std::to_string(max_pixels) + ")");
  }
}

// Whether the PNG decodes whole: libpng's simplified API keeps its errors and warnings in the
// image's message instead of printing "libpng error: ..." to stderr as OpenCV's decoder lets it.
// Decoded to grey into a scratch buffer and thrown away: OpenCV then decodes it as before.
bool PngDecodes(const std::string& bytes, std::string& message) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    message = image.message;
    return false;
  }
  image.format = PNG_FORMAT_GRAY;
  std::vector<unsigned char> grey(PNG_IMAGE_SIZE(image));
  const bool ok = png_image_finish_read(&image, nullptr, grey.data(), 0, nullptr) != 0;
  if (!ok) message = image.message;
  png_image_free(&image);
  return ok;
}

std::uint32_t BigEndian32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

}  // namespace

void CheckImageFilePixels(const std::string& path, const std::string& what,
                          std::int64_t max_pixels) {
  RequireRegularFile(path, what);
  const std::string bytes = ReadWholeFile(path);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  char message[JMSG_LENGTH_MAX] = "";
  if (bytes.size() >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF) {
    JpegSize size;
    if (!ReadJpegSize(data, bytes.size(), size, message)) {
      throw Error(path + ": corrupt or truncated JPEG (" + message + ")");
    }
    CheckPixels(path, what, size.width, size.height, max_pixels);
    return;
  }
  static const char kPng[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() >= 24 && bytes.compare(0, 8, kPng, 8) == 0) {
    CheckPixels(path, what, BigEndian32(bytes, 16), BigEndian32(bytes, 20), max_pixels);
    std::string why;
    if (!PngDecodes(bytes, why)) throw Error(path + ": corrupt or truncated PNG (" + why + ")");
  }
}

cv::Mat ReadImageFile(const std::string& path, const std::string& what, std::int64_t max_pixels,
                      bool unchanged) {
  RequireRegularFile(path, what);
  const std::string bytes = ReadWholeFile(path);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  char message[JMSG_LENGTH_MAX] = "";
  if (bytes.size() >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF) {
    JpegSize size;
    if (!ReadJpegSize(data, bytes.size(), size, message)) {
      throw Error(path + ": corrupt or truncated JPEG (" + message + ")");
    }
    CheckPixels(path, what, size.width, size.height, max_pixels);
    cv::Mat bgr(size.height, size.width, CV_8UC3);
    if (!DecodeJpeg(data, bytes.size(), bgr.data, size.width, size.height, message)) {
      throw Error(path + ": corrupt or truncated JPEG (" + message + ")");
    }
    return bgr;
  }
  // A PNG's size is in its IHDR chunk, the first one, at bytes 16..23.
  static const char kPng[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() >= 24 && bytes.compare(0, 8, kPng, 8) == 0) {
    CheckPixels(path, what, BigEndian32(bytes, 16), BigEndian32(bytes, 20), max_pixels);
    std::string why;
    if (!PngDecodes(bytes, why)) throw Error(path + ": corrupt or truncated PNG (" + why + ")");
  }
  const std::vector<unsigned char> buffer(bytes.begin(), bytes.end());
  cv::Mat img = cv::imdecode(buffer, unchanged ? cv::IMREAD_UNCHANGED : cv::IMREAD_COLOR);
  if (img.empty()) throw Error(path + ": " + what + " is not a readable image");
  CheckPixels(path, what, img.cols, img.rows, max_pixels);
  return img;
}

}  // namespace fp
