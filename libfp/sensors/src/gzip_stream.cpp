#include "fp/sensors/gzip_stream.h"

#include <sys/stat.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "fp/common/error.h"

namespace fp {
namespace {

constexpr unsigned kBufferBytes = 1u << 17;         // zlib's input buffer of an output stream
constexpr unsigned kPieceBytes = kBufferBytes / 2;  // what one gzwrite is given, copied

std::string ZlibReason(gzFile f, int* code = nullptr) {
  int err = Z_OK;
  const char* text = gzerror(f, &err);
  if (code) *code = err;
  if (err == Z_ERRNO) return std::strerror(errno);
  if (!text || !*text) return "zlib error " + std::to_string(err);
  // zlib's message starts with the file's path, which the caller's message names already.
  const std::string message = text;
  const auto colon = message.rfind(": ");
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

}  // namespace

GzipInputStream::GzipInputStream(const std::string& path) : path_(path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) file_size_ = static_cast<uint64_t>(st.st_size);
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw Error(path + ": cannot open rawlog file (" + std::strerror(errno) + ")");
  gzbuffer(f, kBufferBytes);
  file_ = f;
}

GzipInputStream::~GzipInputStream() {
  if (file_) gzclose_r(static_cast<gzFile>(file_));
}

size_t GzipInputStream::Read(void* buffer, size_t count) {
  if (!failure_.empty() || count == 0) return 0;
  auto* f = static_cast<gzFile>(file_);
  size_t done = 0;
  while (done < count) {
    // Pieces smaller than the stream's buffer (gzbuffer above): zlib copies them into it. A
    // piece as large as the buffer is deflated from the caller's memory, and when the file's
    // write fails zlib keeps pointing at it: the close after the error (the destructor, during
    // unwinding, once a panorama's pixels are freed) would deflate freed memory (a SIGSEGV, a
    // heap-use-after-free under ASan).
    const unsigned chunk = static_cast<unsigned>(std::min<size_t>(count - done, kPieceBytes));
    const int n = gzread(f, static_cast<char*>(buffer) + done, chunk);
    if (n < 0) {
      failure_ = "corrupt gzip data (" + ZlibReason(f) + ")";
      break;
    }
    if (n == 0) {
      int err = Z_OK;
      const std::string why = ZlibReason(f, &err);
      // zlib reports a stream that ends before its trailer as Z_BUF_ERROR.
      if (err == Z_BUF_ERROR)
        failure_ = "truncated gzip file (it ends inside the compressed data)";
      else if (err != Z_OK)
        failure_ = "corrupt gzip data (" + why + ")";
      break;
    }
    done += static_cast<size_t>(n);
  }
  bytes_ += done;
  return done;
}

uint64_t GzipInputStream::compressed_position() const {
  const auto off = gzoffset(static_cast<gzFile>(file_));
  return off < 0 ? 0 : static_cast<uint64_t>(off);
}

GzipOutputStream::GzipOutputStream(const std::string& path, const std::string& shown, int level)
    : shown_(shown) {
  // "T" would be transparent; "wb<level>" writes gzip. zlib's gzip header from gzopen holds no
  // time stamp (mtime 0) and no file name.
  const std::string mode = "wb" + std::to_string(level);
  gzFile f = gzopen(path.c_str(), mode.c_str());
  if (!f) throw Error(shown + ": cannot write the rawlog (" + std::strerror(errno) + ")");
  gzbuffer(f, kBufferBytes);
  file_ = f;
}

GzipOutputStream::~GzipOutputStream() {
  if (file_) gzclose_w(static_cast<gzFile>(file_));
}

size_t GzipOutputStream::Write(const void* buffer, size_t count) {
  auto* f = static_cast<gzFile>(file_);
  if (!f) throw Error(shown_ + ": write after close");
  size_t done = 0;
  while (done < count) {
    // Pieces smaller than the stream's buffer (gzbuffer above): zlib copies them into it. A
    // piece as large as the buffer is deflated from the caller's memory, and when the file's
    // write fails zlib keeps pointing at it: the close after the error (the destructor, during
    // unwinding, once a panorama's pixels are freed) would deflate freed memory (a SIGSEGV, a
    // heap-use-after-free under ASan).
    const unsigned chunk = static_cast<unsigned>(std::min<size_t>(count - done, kPieceBytes));
    const int n = gzwrite(f, static_cast<const char*>(buffer) + done, chunk);
    if (n <= 0) throw Error(shown_ + ": write failed (" + ZlibReason(f) + ")");
    done += static_cast<size_t>(n);
  }
  bytes_ += done;
  return done;
}

void GzipOutputStream::Close() {
  auto* f = static_cast<gzFile>(file_);
  if (!f) return;
  file_ = nullptr;
  errno = 0;
  const int rc = gzclose_w(f);
  if (rc != Z_OK) {
    const std::string why =
        rc == Z_ERRNO && errno != 0 ? std::strerror(errno) : "zlib error " + std::to_string(rc);
    throw Error(shown_ + ": write failed (" + why + ")");
  }
}

}  // namespace fp
