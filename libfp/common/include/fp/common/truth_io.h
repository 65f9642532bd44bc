// Ground-truth files: where each place (or sensory frame) of a rawlog really was. Two formats
// are read (every line of a file has the same number of fields):
//
//  - ours, one line per sensory frame in rawlog order (what fp-simulate writes):
//      # comment lines start with '#'
//      # timestamp x y phi room place
//      1700000000.250000 3.25 -1.5 1.5708 4 0
//    timestamp (seconds, UNIX epoch, as written by mrpt::Clock::toDouble), pose x y (m) and phi
//    (rad) in the map frame, room id (an integer, -1 where unknown) and place index (an integer;
//    -1 where the frame is not one of the protocol's places);
//  - MRPT's trajectories, `timestamp x y phi` (carmen2rawlog's `.gt.txt`, the `.GT.txt` of
//    MRPT's simulator), with '%' comment lines: poses along the drive, not one per frame
//    (truth_track.h looks a frame up by its timestamp); room and place read as -1.
//
// Fields are separated by blanks.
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

/// Which of the two formats above a truth file is in.
enum class TruthFormat { kPerFrame, kTrajectory };

/// Reads a truth file of either format; `format`, when given, receives which. Throws fp::Error
/// "file:line: reason" for a malformed line (or one whose field count differs from the first's).
std::vector<TruthRecord> ReadTruthFile(const std::string& path, TruthFormat* format = nullptr);

/// The file content for `records`, with a header comment; `comment` lines (without '#') are
/// added to the header.
std::string FormatTruth(const std::vector<TruthRecord>& records,
                        const std::vector<std::string>& comment = {});

/// Writes a truth file atomically.
void WriteTruthFile(const std::string& path, const std::vector<TruthRecord>& records,
                    const std::vector<std::string>& comment = {});

}  // namespace fp
