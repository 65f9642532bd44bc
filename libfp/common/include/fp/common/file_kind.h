// What a file holds, told by its first bytes before any reader parses it, so that a file given
// to the wrong option is named for what it is ("x.fp: a fingerprint file") instead of failing
// deep inside a reader with that reader's internals.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace fp {

enum class FileKind {
  kUnknown,       ///< too short, unreadable, or none of the kinds below: the reader decides
  kGzip,          ///< gzip: a compressed rawlog or a gzipped CARMEN log
  kRawlog,        ///< an uncompressed MRPT rawlog (MRPT's serialization of an object)
  kFingerprints,  ///< "# fingerprints v1" (fingerprint_io.h), or a first line with symbols=
                  ///< bearing=
  kGroundTruth,   ///< "# ground truth v1" (truth_io.h)
  kMap,           ///< "# fingerprint topological map" or "fp-topomap 1" (map_io.h)
  kDescriptors,   ///< "# place descriptors v1" (place_descriptor.h)
  kIni,           ///< an INI file: its first line that is not blank or a comment is "[section]"
  kCarmenLog,     ///< a CARMEN log: its first message is PARAM, FLASER, ODOM, ROBOTLASER1, ...
  kPng,           ///< a PNG image
  kJpeg,          ///< a JPEG image
  kPhotoList,     ///< a CSV photo list: path,label[,x,y,phi] with a .jpg/.jpeg/.png path
};

/// How many first bytes SniffFileKind reads.
inline constexpr std::size_t kSniffBytes = 4096;

/// The kind of the file whose first bytes are `head` (at most kSniffBytes of them).
FileKind SniffBytes(std::string_view head);

/// The kind of the file at `path`, from its first kSniffBytes bytes; kUnknown for anything but
/// a readable regular file (a FIFO is never opened), so the reader reports those as it does.
FileKind SniffFileKind(const std::string& path);

/// "a fingerprint file", "a gzip file (a rawlog or a CARMEN log)", ... ("" for kUnknown).
std::string FileKindName(FileKind kind);

}  // namespace fp
