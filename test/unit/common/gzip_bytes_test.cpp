#include "fp/common/gzip_bytes.h"

#include <gtest/gtest.h>

#include <zlib.h>

#include <string>

namespace fp {
namespace {

// Inflates a gzip member with zlib (windowBits 15 + 16: gzip only).
std::string Gunzip(const std::string& gz, std::size_t expected_size) {
  z_stream s{};
  EXPECT_EQ(inflateInit2(&s, 15 + 16), Z_OK);
  std::string out(expected_size + 16, '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(gz.data()));
  s.avail_in = static_cast<uInt>(gz.size());
  s.next_out = reinterpret_cast<Bytef*>(out.data());
  s.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(inflate(&s, Z_FINISH), Z_STREAM_END);
  out.resize(s.total_out);
  inflateEnd(&s);
  return out;
}

TEST(GzipBytes, IsOneGzipMemberThatInflatesBackToTheBytes) {
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes.push_back(static_cast<char>((i * 7919) % 251));
  bytes += std::string(100000, 'a');
  for (int level : {0, 1, 9}) {
    const std::string gz = GzipBytes(bytes, level);
    ASSERT_GE(gz.size(), 18u);
    EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);  // gzip magic
    EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);
    EXPECT_EQ(Gunzip(gz, bytes.size()), bytes) << "level " << level;
    if (level > 0) {
      EXPECT_LT(gz.size(), bytes.size());
    }
  }
  // No time stamp: equal bytes, equal file.
  EXPECT_EQ(GzipBytes(bytes, 1), GzipBytes(bytes, 1));
  EXPECT_EQ(Gunzip(GzipBytes("", 1), 0), "");
}

}  // namespace
}  // namespace fp
