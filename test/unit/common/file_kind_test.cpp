// The kinds a file's first bytes tell (file_kind.h): each kind from the bytes its writer (or
// MRPT, zlib, libpng, libjpeg) starts a file with, and too short or unknown content as unknown.
#include "fp/common/file_kind.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

namespace fp {
namespace {

using namespace std::string_literals;

TEST(FileKind, EachKindFromItsFirstBytes) {
  EXPECT_EQ(SniffBytes("\x1F\x8B\x08\x00\x00\x00\x00\x00\x00\x03"s), FileKind::kGzip);
  EXPECT_EQ(SniffBytes("\x8D"
                       "CSensoryFrame\x02\x01\x00\x00\x00"s),
            FileKind::kRawlog);
  EXPECT_EQ(SniffBytes("\x91"
                       "CActionCollection\x00"s),
            FileKind::kRawlog);
  EXPECT_EQ(SniffBytes("# fingerprints v1: one per line\nid=0 features=\n"),
            FileKind::kFingerprints);
  EXPECT_EQ(SniffBytes("# ground truth v1: timestamp x y phi room place\n0 1 2 0 3 4\n"),
            FileKind::kGroundTruth);
  EXPECT_EQ(SniffBytes("# fingerprint topological map; see README\nnode id=0\n"), FileKind::kMap);
  EXPECT_EQ(SniffBytes("fp-topomap 1\nnode id=0\n"), FileKind::kMap);
  EXPECT_EQ(SniffBytes("# mine\nid=q symbols=cv u=0.9,0.8 bearing=0.1,1.2\n"),
            FileKind::kFingerprints);
  EXPECT_EQ(SniffBytes("# place descriptors v1 (peer baselines): id label colour\n"),
            FileKind::kDescriptors);
  EXPECT_EQ(SniffBytes("# a comment\n; another\n\n[matching]\ncolour_weight = 0.3\n"),
            FileKind::kIni);
  EXPECT_EQ(SniffBytes("# CARMEN Logfile\nPARAM robot_frontlaser_offset 0.0 nohost 0\n"),
            FileKind::kCarmenLog);
  EXPECT_EQ(SniffBytes("FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 0 host 0\n"), FileKind::kCarmenLog);
  EXPECT_EQ(SniffBytes("ODOM 0 0 0 0 0 0 0 nohost 0\n"), FileKind::kCarmenLog);
  EXPECT_EQ(SniffBytes("\x89PNG\r\n\x1A\n\x00\x00\x00\x0DIHDR"s), FileKind::kPng);
  EXPECT_EQ(SniffBytes("\xFF\xD8\xFF\xE0\x00\x10JFIF"s), FileKind::kJpeg);
  EXPECT_EQ(SniffBytes("file,place\nhall.jpg,hall\n"), FileKind::kPhotoList);
  EXPECT_EQ(SniffBytes("photos/a.JPG,kitchen,1.0,2.0,0.5\n"), FileKind::kPhotoList);
  EXPECT_EQ(SniffBytes("a.png,office\r\n"), FileKind::kPhotoList);
}

TEST(FileKind, TooShortOrUnknownIsUnknown) {
  EXPECT_EQ(SniffBytes(""), FileKind::kUnknown);
  EXPECT_EQ(SniffBytes("\x1F"), FileKind::kUnknown);
  EXPECT_EQ(SniffBytes("\x8D"
                       "CSensory"s),
            FileKind::kUnknown);  // the class name cut off
  EXPECT_EQ(SniffBytes("\x89PN"), FileKind::kUnknown);
  EXPECT_EQ(SniffBytes("\xFF\xD8"), FileKind::kUnknown);
  EXPECT_EQ(SniffBytes("# fingerprints"), FileKind::kUnknown);
  EXPECT_EQ(SniffBytes("# only a comment\n\n"), FileKind::kUnknown);
  EXPECT_EQ(SniffBytes("0.0 1.0 2.0 0.1\n"), FileKind::kUnknown);         // MRPT's ground truth
  EXPECT_EQ(SniffBytes("key = value\n[section]\n"), FileKind::kUnknown);  // the INI reader says
  EXPECT_EQ(SniffBytes("hello world\n"), FileKind::kUnknown);
  EXPECT_EQ(SniffBytes("a,b,c\n"), FileKind::kUnknown);
  EXPECT_EQ(SniffBytes("[section\x00]\n"s), FileKind::kUnknown);  // binary: no text format
  EXPECT_EQ(SniffBytes("\x85"
                       "c d e\x00"s),
            FileKind::kUnknown);  // not a class name
  // A first line longer than the bytes read is not judged.
  EXPECT_EQ(SniffBytes("[" + std::string(kSniffBytes, 'a')), FileKind::kUnknown);
}

TEST(FileKind, FromAFile) {
  const std::string path = ::testing::TempDir() + "/file_kind_" + std::to_string(::getpid());
  {
    std::ofstream out(path, std::ios::binary);
    out << "# fingerprints v1\n" << std::string(10000, '\n');
  }
  EXPECT_EQ(SniffFileKind(path), FileKind::kFingerprints);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << "\x1F";
  EXPECT_EQ(SniffFileKind(path), FileKind::kUnknown);
  std::remove(path.c_str());
  EXPECT_EQ(SniffFileKind(path), FileKind::kUnknown);  // not there: the reader says so
  EXPECT_EQ(SniffFileKind(::testing::TempDir()), FileKind::kUnknown);  // a directory
  EXPECT_EQ(FileKindName(FileKind::kFingerprints), "a fingerprint file");
  EXPECT_EQ(FileKindName(FileKind::kUnknown), "");
}

}  // namespace
}  // namespace fp
