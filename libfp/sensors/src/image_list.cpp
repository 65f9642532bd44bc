#include "fp/sensors/image_list.h"

#include <mrpt/system/filesystem.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "fp/common/error.h"
#include "fp/common/input_file.h"
#include "fp/common/line_reader.h"

namespace fp {

namespace {
std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

double ParseNumber(const std::string& s, const std::string& file, std::size_t line,
                   const char* what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v)) {
    throw ParseError(file, line, std::string(what) + " '" + s + "' is not a number");
  }
  return v;
}
}  // namespace

std::vector<ImageListEntry> ReadImageList(const std::string& csv_path) {
  RequireRegularFile(csv_path, "image list");
  std::ifstream in(csv_path);
  if (!in) throw Error(csv_path + ": cannot open the image list");
  std::string folder = mrpt::system::extractFileDirectory(csv_path);
  std::vector<ImageListEntry> entries;
  std::string text;
  ContentLineReader lines(in, csv_path);
  while (lines.Next(text)) {
    const std::size_t line = lines.number();
    const std::string t = Trim(text);
    std::vector<std::string> fields;
    std::stringstream ss(t);
    std::string field;
    while (std::getline(ss, field, ',')) fields.push_back(Trim(field));
    if (!t.empty() && t.back() == ',') fields.emplace_back();
    if (entries.empty() && fields.size() >= 2 && (fields[1] == "label" || fields[1] == "place")) {
      continue;  // header
    }
    if (fields.size() != 2 && fields.size() != 5) {
      throw ParseError(csv_path, line,
                       "expected path,label or path,label,x,y,phi (" +
                           std::to_string(fields.size()) + " fields)");
    }
    ImageListEntry e;
    e.line = line;
    if (fields[0].empty()) throw ParseError(csv_path, line, "empty image path");
    if (fields[1].empty()) throw ParseError(csv_path, line, "empty label");
    if (fields[1].find_first_of(" \t") != std::string::npos) {
      throw ParseError(csv_path, line, "label '" + fields[1] + "' contains blanks");
    }
    e.path = fields[0][0] == '/' || folder.empty() ? fields[0] : folder + "/" + fields[0];
    e.label = fields[1];
    if (fields.size() == 5) {
      e.pose = Pose2D{ParseNumber(fields[2], csv_path, line, "x"),
                      ParseNumber(fields[3], csv_path, line, "y"),
                      ParseNumber(fields[4], csv_path, line, "phi")};
    }
    entries.push_back(e);
  }
  return entries;
}

}  // namespace fp
