#include "fp/common/truth_io.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/input_file.h"
#include "fp/common/line_reader.h"
#include "fp/common/text_format.h"

namespace fp {

std::vector<TruthRecord> ReadTruthFile(const std::string& path, TruthFormat* format) {
  RequireRegularFile(path, "truth file");
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open truth file");
  std::vector<TruthRecord> out;
  std::string line;
  ContentLineReader lines(in, path);
  std::size_t fields_per_line = 0;  // of the first content line: 6 (ours) or 4 (MRPT's)
  while (lines.Next(line)) {
    const std::size_t number = lines.number();
    std::istringstream ss(line);
    std::vector<std::string> fields;
    for (std::string f; ss >> f;) fields.push_back(f);
    // A line of other blanks (\v, \f: content to the line reader) has no field: skipped, not
    // read past the end of `fields` (the truth-file fuzz harness tries such lines).
    if (fields.empty()) continue;
    if (fields.front().front() == '%') continue;  // MRPT's comment lines
    if (fields_per_line == 0) {
      if (fields.size() != 6 && fields.size() != 4) {
        throw ParseError(path, number,
                         "expected 'timestamp x y phi room place' (or MRPT's 'timestamp x y "
                         "phi'), got " +
                             std::to_string(fields.size()) + " fields");
      }
      fields_per_line = fields.size();
    }
    if (fields.size() != fields_per_line) {
      throw ParseError(path, number,
                       std::to_string(fields.size()) + " fields where the first line has " +
                           std::to_string(fields_per_line));
    }
    TruthRecord r;
    std::istringstream values(line);
    values >> r.timestamp >> r.pose.x >> r.pose.y >> r.pose.phi;
    if (fields_per_line == 6) values >> r.room >> r.place;
    std::string extra;
    if (!values || (values >> extra)) {
      throw ParseError(path, number,
                       fields_per_line == 6 ? "expected 'timestamp x y phi room place'"
                                            : "expected 'timestamp x y phi'");
    }
    if (!std::isfinite(r.timestamp) || !std::isfinite(r.pose.x) || !std::isfinite(r.pose.y) ||
        !std::isfinite(r.pose.phi)) {
      throw ParseError(path, number, "non-finite number");
    }
    out.push_back(r);
  }
  if (format) *format = fields_per_line == 4 ? TruthFormat::kTrajectory : TruthFormat::kPerFrame;
  return out;
}

std::string FormatTruth(const std::vector<TruthRecord>& records,
                        const std::vector<std::string>& comment) {
  std::string out = "# ground truth v1: timestamp x y phi room place\n";
  for (const auto& c : comment) out += "# " + c + "\n";
  for (const auto& r : records) {
    out += Printf("%.6f %.4f %.4f %.5f %d %d\n", r.timestamp, r.pose.x, r.pose.y, r.pose.phi,
                  r.room, r.place);
  }
  return out;
}

void WriteTruthFile(const std::string& path, const std::vector<TruthRecord>& records,
                    const std::vector<std::string>& comment) {
  WriteFileAtomically(path, FormatTruth(records, comment));
}

}  // namespace fp
