#include "fp/common/gzip_bytes.h"

#include <zlib.h>

#include <limits>

#include "fp/common/error.h"

namespace fp {

std::string GzipBytes(const std::string& bytes, int level) {
  if (bytes.size() > std::numeric_limits<uInt>::max()) {
    throw Error("gzip: " + std::to_string(bytes.size()) + " bytes, over zlib's 4 GiB");
  }
  z_stream s{};
  // 15 + 16: the largest window, with a gzip header and trailer instead of zlib's.
  if (deflateInit2(&s, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw Error("gzip: cannot start the compressor (level " + std::to_string(level) + ")");
  }
  // deflateBound counts the gzip header and trailer: one deflate call finishes the stream.
  std::string out(deflateBound(&s, static_cast<uLong>(bytes.size())), '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  s.avail_in = static_cast<uInt>(bytes.size());
  s.next_out = reinterpret_cast<Bytef*>(out.data());
  s.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&s, Z_FINISH);
  out.resize(s.total_out);
  deflateEnd(&s);
  if (rc != Z_STREAM_END)
    throw Error("gzip: compression failed (zlib error " + std::to_string(rc) + ")");
  return out;
}

}  // namespace fp
