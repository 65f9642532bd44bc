// Helpers of the fp-simulate tests: synthetic box worlds and reading rawlogs back.
#pragma once

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fp/simulation/floorplan_world.h"

namespace fp::testing {

/// A `side`×`side` cell box with one-cell walls all around; one room inside.
inline FloorplanWorld BoxWorld(int side, const WorldOptions& options, std::uint32_t seed = 1) {
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(side) * side, 0);
  std::vector<int> rooms(occ.size(), 0);
  for (int r = 0; r < side; ++r) {
    for (int c = 0; c < side; ++c) {
      if (r == 0 || c == 0 || r == side - 1 || c == side - 1) {
        occ[r * side + c] = 1;
        rooms[r * side + c] = -1;
      }
    }
  }
  return FloorplanWorld(side, side, occ, rooms, options, seed);
}

/// The objects of an actions/sensory-frames rawlog, in order.
struct RawlogContent {
  std::vector<mrpt::obs::CActionCollection::Ptr> actions;
  std::vector<mrpt::obs::CSensoryFrame::Ptr> frames;
  std::size_t other = 0;
};

inline RawlogContent ReadRawlog(const std::string& path) {
  RawlogContent out;
  mrpt::io::CFileGZInputStream in(path);
  auto arch = mrpt::serialization::archiveFrom(in);
  for (;;) {
    mrpt::serialization::CSerializable::Ptr obj;
    try {
      obj = arch.ReadObject();
    } catch (const std::exception&) {
      break;  // end of file
    }
    if (auto a = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(obj)) {
      out.actions.push_back(a);
    } else if (auto f = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj)) {
      out.frames.push_back(f);
    } else {
      ++out.other;
    }
  }
  return out;
}

}  // namespace fp::testing
