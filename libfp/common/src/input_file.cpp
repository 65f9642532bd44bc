#include "fp/common/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "fp/common/error.h"

namespace fp {

void RequireRegularFile(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) throw Error(path + ": " + what + " not found");
    throw Error(path + ": cannot open " + what + " (" + std::strerror(errno) + ")");
  }
  if (S_ISDIR(st.st_mode)) throw Error(path + ": is a directory, not a " + what);
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISFIFO(st.st_mode)   ? "a FIFO"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "a device";
    throw Error(path + ": is " + kind + ", not a regular file (a " + what + " must be a file)");
  }
}

}  // namespace fp
