#include "fp/test/rawlog_content.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <exception>

namespace fp::test {

RawlogContent ReadRawlogContent(const std::string& path) {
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

}  // namespace fp::test
