// MRPT streams over zlib's gzFile, for rawlogs (plain or gzip, as MRPT reads and writes them),
// because MRPT's CFileGZInputStream / CFileGZOutputStream hide what zlib knows: a gzip file cut
// short reads as a clean end of file (an empty or shorter log), corrupt data as whatever it
// decodes to, and a failed write or final flush (a full disk) is not reported. These report each
// as one fp::Error naming the file. The input also counts uncompressed bytes (an end of file
// inside an object is truncation) and gives the compressed position for progress.
#pragma once

#include <mrpt/io/CStream.h>

#include <cstdint>
#include <string>

namespace fp {

class GzipInputStream : public mrpt::io::CStream {
 public:
  /// Opens `path` (gzip or plain: zlib reads both); throws fp::Error naming it on failure.
  explicit GzipInputStream(const std::string& path);
  ~GzipInputStream() override;
  GzipInputStream(const GzipInputStream&) = delete;
  GzipInputStream& operator=(const GzipInputStream&) = delete;

  /// Reads up to `count` bytes; 0 at the end. A truncated or corrupt gzip stream is not an end:
  /// it is recorded (failure()) and 0 returned, so that MRPT's archive stops with an EOF.
  size_t Read(void* buffer, size_t count) override;
  size_t Write(const void*, size_t) override { return 0; }
  uint64_t Seek(int64_t, TSeekOrigin) override { return bytes_; }
  /// The file's size on disk (compressed).
  uint64_t getTotalBytesCount() const override { return file_size_; }
  /// Uncompressed bytes read so far.
  uint64_t getPosition() const override { return bytes_; }
  /// Compressed bytes consumed so far: with getTotalBytesCount, the progress through the file.
  uint64_t compressed_position() const;
  /// Why the stream stopped early ("truncated ...", "corrupt ..."); empty if it did not.
  const std::string& failure() const { return failure_; }

 private:
  std::string path_;
  void* file_ = nullptr;  // gzFile
  uint64_t file_size_ = 0;
  uint64_t bytes_ = 0;
  std::string failure_;
};

class GzipOutputStream : public mrpt::io::CStream {
 public:
  /// Creates `path` (gzip, `level` 0..9, no time stamp in the header: equal content gives equal
  /// bytes); throws fp::Error naming `shown` when it cannot.
  GzipOutputStream(const std::string& path, const std::string& shown, int level);
  /// Closes without reporting (after an error); Close() reports.
  ~GzipOutputStream() override;
  GzipOutputStream(const GzipOutputStream&) = delete;
  GzipOutputStream& operator=(const GzipOutputStream&) = delete;

  size_t Read(void*, size_t) override { return 0; }
  /// Writes all of `count` bytes or throws fp::Error "SHOWN: write failed (REASON)".
  size_t Write(const void* buffer, size_t count) override;
  uint64_t Seek(int64_t, TSeekOrigin) override { return bytes_; }
  uint64_t getTotalBytesCount() const override { return bytes_; }
  uint64_t getPosition() const override { return bytes_; }
  /// Flushes the compressor and closes the file, checked (the last bytes are written here).
  void Close();

 private:
  std::string shown_;
  void* file_ = nullptr;  // gzFile
  uint64_t bytes_ = 0;
};

}  // namespace fp
