#include "fp/tools/input_kind.h"

#include <algorithm>

#include "fp/common/error.h"

namespace fp {
namespace {

// Where a file of `kind` at `path` comes from, or which option takes it.
std::string Hint(FileKind kind, const std::string& path) {
  switch (kind) {
    case FileKind::kGzip:
      return "a rawlog is read by topo-slam -i, fp-extract -i; a CARMEN log by fp-simulate "
             "--carmen";
    case FileKind::kRawlog:
      return "fp-extract -i " + path + " -o X.fp makes its fingerprints";
    case FileKind::kFingerprints:
      return "fp-extract -i X.rawlog -o " + path + " made it";
    case FileKind::kGroundTruth:
      return "fp-simulate --truth-out made it; it is read by --truth";
    case FileKind::kMap:
      return "topo-slam --map-out made it; it is read by topo-slam --map-in";
    case FileKind::kDescriptors:
      return "fp-extract --descriptors made it; it is read by --descriptors";
    case FileKind::kIni:
      return "a config, read by --config";
    case FileKind::kCarmenLog:
      return "fp-simulate --carmen " + path + " -o X.rawlog makes a rawlog of it";
    case FileKind::kPng:
    case FileKind::kJpeg:
      return "an image: a floor plan is read by --floorplan, photos are listed in a CSV for "
             "--images";
    case FileKind::kPhotoList:
      return "read by fp-extract --images, fp-calibrate --images, fp-simulate --photos";
    case FileKind::kUnknown:
      break;
  }
  return "";
}

}  // namespace

void RequireInputKind(const std::string& option, const std::string& path,
                      std::initializer_list<FileKind> accepted, const std::string& wanted) {
  if (path.empty()) return;
  const FileKind kind = SniffFileKind(path);
  if (kind == FileKind::kUnknown ||
      std::find(accepted.begin(), accepted.end(), kind) != accepted.end()) {
    return;
  }
  throw Error(path + ": " + FileKindName(kind) + "; " + option + " wants " + wanted + " (" +
              Hint(kind, path) + ")");
}

}  // namespace fp
