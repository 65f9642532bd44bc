// Ground-truth files: where each place (or sensory frame) of a rawlog really was.
//
//   # comment lines start with '#'
//   # timestamp x y phi room place
//   1700000000.250000 3.25 -1.5 1.5708 4 0
//
// One line per place / sensory frame, in rawlog order: timestamp (seconds, UNIX epoch, as
// written by mrpt::Clock::toDouble), pose x y (m) and phi (rad) in the map frame, room id (an
// integer, -1 where unknown) and place index (an integer; -1 where the frame is not one of
// the protocol's places). Fields are separated by blanks.
#pragma once

#include <string>
#include <vector>

#include "fp/common/pose.h"

namespace fp {

struct TruthRecord {
  double timestamp = 0.0;
  Pose2D pose;
  int room = -1;
  int place = -1;
};

/// Reads a truth file; throws fp::Error "file:line: reason" for a malformed line.
std::vector<TruthRecord> ReadTruthFile(const std::string& path);

/// The file content for `records`, with a header comment; `comment` lines (without '#') are
/// added to the header.
std::string FormatTruth(const std::vector<TruthRecord>& records,
                        const std::vector<std::string>& comment = {});

/// Writes a truth file atomically.
void WriteTruthFile(const std::string& path, const std::vector<TruthRecord>& records,
                    const std::vector<std::string>& comment = {});

}  // namespace fp
