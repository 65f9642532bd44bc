#include "fp/common/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fp/common/error.h"
#include "fp/common/input_file.h"

namespace fp {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/fp_atomic_XXXXXX";
    dir_ = ::mkdtemp(pattern);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }
  static std::string Read(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  int TempFiles() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) {
      n += e.path().filename().string().find(".tmp.") != std::string::npos;
    }
    return n;
  }
  std::string dir_;
};

TEST_F(AtomicFileTest, ReplacesARegularFileAndLeavesNoTemp) {
  WriteFileAtomically(Path("a.txt"), "old");
  WriteFileAtomically(Path("a.txt"), "new");
  EXPECT_EQ(Read(Path("a.txt")), "new");
  EXPECT_EQ(TempFiles(), 0);
}

TEST_F(AtomicFileTest, FollowsASymlinkAndKeepsIt) {
  WriteFileAtomically(Path("real.txt"), "old");
  fs::create_symlink("real.txt", Path("link.txt"));
  WriteFileAtomically(Path("link.txt"), "new");
  EXPECT_TRUE(fs::is_symlink(Path("link.txt")));
  EXPECT_EQ(Read(Path("real.txt")), "new");
}

// Through a symlink of our own, so that a broken build cannot replace /dev/null itself.
TEST_F(AtomicFileTest, WritesThroughADeviceInsteadOfReplacingIt) {
  fs::create_symlink("/dev/null", Path("null"));
  WriteFileAtomically(Path("null"), "anything");
  EXPECT_TRUE(fs::is_symlink(Path("null")));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(TempFiles(), 0);
}

TEST_F(AtomicFileTest, AFullDeviceIsAnErrorNamingThePath) {
  fs::create_symlink("/dev/full", Path("full"));
  try {
    WriteFileAtomically(Path("full"), std::string(1 << 16, 'x'));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), Path("full") + ": write failed (No space left on device)");
  }
}

TEST_F(AtomicFileTest, AFifoWithoutReaderIsAnErrorNotAHang) {
  ASSERT_EQ(::mkfifo(Path("pipe").c_str(), 0600), 0);
  EXPECT_THROW(CheckWritable(Path("pipe")), Error);
  EXPECT_THROW(WriteFileAtomically(Path("pipe"), "x"), Error);
}

TEST_F(AtomicFileTest, RemovesTheStaleTempOfAKilledWriterButNotOfALiveOne) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // a pid whose process is gone, as after a kill -9
  const std::string stale = Path("a.txt.tmp." + std::to_string(child));
  const std::string live = Path("a.txt.tmp." + std::to_string(::getppid()));
  // A library's own atomic write into a PendingFile's temp path (MRPT's map.graph) nests one.
  const std::string nested = stale + ".tmp." + std::to_string(child);
  const std::string other = Path("a.txt.tmp." + std::to_string(child) + "x");  // not a temp
  std::ofstream(stale) << "half";
  std::ofstream(nested) << "half";
  std::ofstream(live) << "busy";
  std::ofstream(other) << "mine";
  WriteFileAtomically(Path("a.txt"), "new");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(nested));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
}

TEST_F(AtomicFileTest, CommitAllRenamesNothingBeforeEveryFileIsWritten) {
  WriteFileAtomically(Path("a.txt"), "old a");
  WriteFileAtomically(Path("b.txt"), "old b");
  {
    PendingFile a(Path("a.txt")), b(Path("b.txt"));
    a.Write("new a");
    // b fails before the commit: the run throws and neither file changes.
  }
  EXPECT_EQ(Read(Path("a.txt")), "old a");
  EXPECT_EQ(TempFiles(), 0);
  PendingFile a(Path("a.txt")), b(Path("b.txt"));
  a.Write("new a");
  b.Write("new b");
  PendingFile::CommitAll({&a, &b});
  EXPECT_EQ(Read(Path("a.txt")), "new a");
  EXPECT_EQ(Read(Path("b.txt")), "new b");
}

TEST_F(AtomicFileTest, OutputsAreCheckedBeforeTheWork) {
  EXPECT_NO_THROW(CheckWritable(Path("new.txt")));
  EXPECT_THROW(CheckWritable(Path("no/such/folder.txt")), Error);
  EXPECT_THROW(CheckWritable(dir_), Error);  // a directory
  EXPECT_NO_THROW(CheckWritableFolder(Path("to_create")));
  EXPECT_THROW(CheckWritableFolder(Path("no/such")), Error);
}

TEST_F(AtomicFileTest, InputsMustBeRegularFiles) {
  ASSERT_EQ(::mkfifo(Path("pipe").c_str(), 0600), 0);
  EXPECT_THROW(RequireRegularFile(Path("pipe"), "truth file"), Error);
  EXPECT_THROW(RequireRegularFile(dir_, "truth file"), Error);
  EXPECT_THROW(ReadWholeFile(dir_), Error);
  try {
    RequireRegularFile(Path("missing"), "truth file");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), Path("missing") + ": truth file not found");
  }
}

}  // namespace
}  // namespace fp
