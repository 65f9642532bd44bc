#include "fp/test/temp_paths.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace fp::test {
namespace {

// The process's root, made on first use (mkdtemp: a fresh name, no race between the test
// processes that ctest runs side by side) and removed by its destructor at exit. A forked child
// that exits normally must not remove its parent's files: only the process that made it does.
class TempRoot {
 public:
  std::string NewFolder() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (path_.empty()) {
      // $TMPDIR, else /tmp (std::filesystem's choice on POSIX).
      const std::string pattern =
          (std::filesystem::temp_directory_path() / "fp_tests_XXXXXX").string();
      std::vector<char> buffer(pattern.begin(), pattern.end());
      buffer.push_back('\0');
      if (!::mkdtemp(buffer.data())) {
        throw std::runtime_error("TempPath: cannot make a temporary folder " + pattern);
      }
      path_ = buffer.data();
      owner_ = ::getpid();
    }
    const std::string folder = path_ + "/" + std::to_string(next_++);
    std::filesystem::create_directory(folder);
    return folder;
  }

  ~TempRoot() {
    if (path_.empty() || ::getpid() != owner_) return;
    if (std::getenv("FP_KEEP_TEST_FILES")) {
      std::fprintf(stderr, "test files kept in %s\n", path_.c_str());
      return;
    }
    std::error_code ignored;  // nothing to do about a file that will not go at exit
    std::filesystem::remove_all(path_, ignored);
  }

 private:
  std::mutex mutex_;
  std::string path_;
  pid_t owner_ = 0;
  int next_ = 0;
};

TempRoot& Root() {
  static TempRoot root;
  return root;
}

}  // namespace

std::string TempPath(const std::string& name) {
  return Root().NewFolder() + "/" + name;
}

}  // namespace fp::test
