#include "fp/common/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>

#include "fp/common/error.h"

namespace fp {

void WriteFileAtomically(const std::string& path, const std::string& content) {
  // The pid keeps two processes writing the same target from sharing a temp file.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw Error(path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error(path + ": cannot replace the file (" + reason + ")");
  }
}

void WriteFileAtomicallyWith(const std::string& path, const std::string& what,
                             const std::function<bool(const std::string& temp_path)>& write) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  bool written = false;
  try {
    written = write(tmp);
  } catch (const std::exception&) {
    written = false;
  }
  if (!written) {
    std::remove(tmp.c_str());
    throw Error(path + ": cannot write " + what);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw Error(path + ": cannot replace the file (" + reason + ")");
  }
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace fp
