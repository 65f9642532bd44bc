#include "fp/common/file_kind.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <vector>

namespace fp {
namespace {

bool StartsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// The lines of `head` (the last one may be cut off), each without its '\r'.
std::vector<std::string_view> Lines(std::string_view head) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < head.size()) {
    std::size_t end = head.find('\n', start);
    if (end == std::string_view::npos) end = head.size();
    std::string_view l = head.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back(l);
    start = end + 1;
  }
  return lines;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool EndsWithImageExtension(std::string_view path) {
  std::string lower(path);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* ext : {".jpg", ".jpeg", ".png"}) {
    const std::string_view e(ext);
    if (lower.size() > e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0) {
      return true;
    }
  }
  return false;
}

// MRPT's serialization of an object (CArchive::WriteObject): one byte 0x80 | the length of the
// class name, then the name (CSensoryFrame, CActionCollection, CObservation2DRangeScan, ...).
bool IsMrptObject(std::string_view head) {
  if (head.empty()) return false;
  const auto first = static_cast<unsigned char>(head[0]);
  const std::size_t length = first & 0x7Fu;
  if ((first & 0x80u) == 0 || length < 2 || head.size() < 1 + length) return false;
  const std::string_view name = head.substr(1, length);
  if (name[0] != 'C' && !StartsWith(name, "mrpt::")) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':';
  });
}

// The first line that is not blank nor a comment ('#', ';'), as the readers skip them.
std::string_view FirstContentLine(const std::vector<std::string_view>& lines) {
  for (std::string_view l : lines) {
    const std::string_view t = Trim(l);
    if (t.empty() || t[0] == '#' || t[0] == ';') continue;
    return t;
  }
  return {};
}

bool IsCarmenMessage(std::string_view line) {
  const std::string_view word = line.substr(0, line.find_first_of(" \t"));
  for (const char* m : {"PARAM", "FLASER", "RLASER", "ODOM", "ROBOTLASER1", "ROBOTLASER2",
                        "RAWLASER1", "RAWLASER2", "TRUEPOS", "SYNC", "NMEAGGA"}) {
    if (word == m) return true;
  }
  return false;
}

// path,label or path,label,x,y,phi with an image path, or its header path,label.
bool IsPhotoListLine(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        Trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (fields.size() != 2 && fields.size() != 5) return false;
  return EndsWithImageExtension(fields[0]) || fields[1] == "label" || fields[1] == "place";
}

}  // namespace

FileKind SniffBytes(std::string_view head) {
  head = head.substr(0, kSniffBytes);
  if (StartsWith(head, "\x1F\x8B")) return FileKind::kGzip;
  if (StartsWith(head, "\x89PNG\r\n\x1A\n")) return FileKind::kPng;
  if (StartsWith(head, "\xFF\xD8\xFF")) return FileKind::kJpeg;
  if (IsMrptObject(head)) return FileKind::kRawlog;
  // The text formats: binary bytes make none of them.
  if (head.find('\0') != std::string_view::npos) return FileKind::kUnknown;
  if (StartsWith(head, "# fingerprints v1")) return FileKind::kFingerprints;
  if (StartsWith(head, "# ground truth v1")) return FileKind::kGroundTruth;
  if (StartsWith(head, "# fingerprint topological map")) return FileKind::kMap;
  if (StartsWith(head, "# place descriptors v1")) return FileKind::kDescriptors;
  const std::vector<std::string_view> lines = Lines(head);
  // A line cut off at the end of `head` is not judged.
  const bool whole_first = head.size() < kSniffBytes || lines.size() > 1;
  const std::string_view first = FirstContentLine(lines);
  if (first.empty() || !whole_first) return FileKind::kUnknown;
  if (first.front() == '[' && first.back() == ']') return FileKind::kIni;
  // The formats' own first lines, when a file has no header comment (written by hand).
  if (StartsWith(first, "fp-topomap ")) return FileKind::kMap;
  if (first.find("symbols=") != std::string_view::npos &&
      first.find("bearing=") != std::string_view::npos) {
    return FileKind::kFingerprints;
  }
  if (IsCarmenMessage(first)) return FileKind::kCarmenLog;
  if (IsPhotoListLine(first)) return FileKind::kPhotoList;
  return FileKind::kUnknown;
}

FileKind SniffFileKind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return FileKind::kUnknown;
  std::ifstream in(path, std::ios::binary);
  if (!in) return FileKind::kUnknown;
  std::string head(kSniffBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return SniffBytes(head);
}

std::string FileKindName(FileKind kind) {
  switch (kind) {
    case FileKind::kUnknown:
      return "";
    case FileKind::kGzip:
      return "a gzip file (a rawlog or a CARMEN log)";
    case FileKind::kRawlog:
      return "an MRPT rawlog";
    case FileKind::kFingerprints:
      return "a fingerprint file";
    case FileKind::kGroundTruth:
      return "a ground truth file";
    case FileKind::kMap:
      return "a map file";
    case FileKind::kDescriptors:
      return "a descriptor file";
    case FileKind::kIni:
      return "an INI file";
    case FileKind::kCarmenLog:
      return "a CARMEN log";
    case FileKind::kPng:
      return "a PNG image";
    case FileKind::kJpeg:
      return "a JPEG image";
    case FileKind::kPhotoList:
      return "a CSV photo list";
  }
  return "";
}

}  // namespace fp
