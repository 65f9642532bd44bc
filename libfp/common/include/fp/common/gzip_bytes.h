// Gzip in memory, for outputs that are gzip files (topo-slam's map.3Dscene): the bytes are made
// here and written by the checked writers of atomic_file.h. MRPT's own ways leave errors out:
// COpenGLScene::saveToFile writes through CFileGZOutputStream, which reports neither a failed
// write nor a failed final flush, and mrpt::io::zip::compress_gz_data_block goes through a
// temporary file in /tmp that it does not check either.
#pragma once

#include <string>

namespace fp {

/// `bytes` as one gzip member (RFC 1952; `level` 0..9, no time stamp or file name in the
/// header, so equal bytes give an equal file), as zlib's gzopen / MRPT's CFileGZOutputStream
/// write it. Throws fp::Error on a zlib failure (out of memory) or input over 4 GiB.
std::string GzipBytes(const std::string& bytes, int level);

}  // namespace fp
