// Lists of 360° photographs to fingerprint without a rawlog (fp-extract --images): a CSV with
// one photo per line, `path,label[,x,y,phi]`. Relative paths are relative to the CSV's folder;
// blank lines and lines starting with '#' are ignored; a first line whose second field is
// "label" or "place" is a header.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fp/model/fingerprint.h"

namespace fp {

struct ImageListEntry {
  std::string path;  ///< resolved (relative paths joined to the CSV's folder)
  std::string label;
  std::optional<Pose2D> pose;
  std::size_t line = 0;  ///< line number in the CSV, for messages
};

/// Reads the list; throws fp::Error "file:line: reason" for a malformed line (wrong number of
/// fields, an empty path, a label with blanks, a pose that is not three numbers), and naming
/// the file when it is missing. Does not check that the images exist.
std::vector<ImageListEntry> ReadImageList(const std::string& csv_path);

}  // namespace fp
