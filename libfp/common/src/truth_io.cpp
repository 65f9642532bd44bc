#include "fp/common/truth_io.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/line_reader.h"

namespace fp {

std::vector<TruthRecord> ReadTruthFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open truth file");
  std::vector<TruthRecord> out;
  std::string line;
  ContentLineReader lines(in, path);
  while (lines.Next(line)) {
    const std::size_t number = lines.number();
    std::istringstream ss(line);
    TruthRecord r;
    std::string extra;
    if (!(ss >> r.timestamp >> r.pose.x >> r.pose.y >> r.pose.phi >> r.room >> r.place)) {
      throw ParseError(path, number, "expected 'timestamp x y phi room place'");
    }
    if (ss >> extra) throw ParseError(path, number, "unexpected field '" + extra + "'");
    if (!std::isfinite(r.timestamp) || !std::isfinite(r.pose.x) || !std::isfinite(r.pose.y) ||
        !std::isfinite(r.pose.phi)) {
      throw ParseError(path, number, "non-finite number");
    }
    out.push_back(r);
  }
  return out;
}

std::string FormatTruth(const std::vector<TruthRecord>& records,
                        const std::vector<std::string>& comment) {
  std::string out = "# ground truth v1: timestamp x y phi room place\n";
  for (const auto& c : comment) out += "# " + c + "\n";
  char buf[160];
  for (const auto& r : records) {
    std::snprintf(buf, sizeof(buf), "%.6f %.4f %.4f %.5f %d %d\n", r.timestamp, r.pose.x, r.pose.y,
                  r.pose.phi, r.room, r.place);
    out += buf;
  }
  return out;
}

void WriteTruthFile(const std::string& path, const std::vector<TruthRecord>& records,
                    const std::vector<std::string>& comment) {
  WriteFileAtomically(path, FormatTruth(records, comment));
}

}  // namespace fp
