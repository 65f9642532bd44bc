// Reading a rawlog back object by object: for the tests of what fp-simulate writes.
#pragma once

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <cstddef>
#include <string>
#include <vector>

namespace fp::test {

/// The objects of an actions/sensory-frames rawlog, in order.
struct RawlogContent {
  std::vector<mrpt::obs::CActionCollection::Ptr> actions;
  std::vector<mrpt::obs::CSensoryFrame::Ptr> frames;
  std::size_t other = 0;  ///< objects of any other class
};

/// Every object of the (gzipped or plain) rawlog at `path`, up to its end.
RawlogContent ReadRawlogContent(const std::string& path);

}  // namespace fp::test
