#include "fp/common/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>

#include "fp/common/error.h"
#include "fp/common/input_file.h"

namespace fp {
namespace {

std::string Reason() {
  return std::strerror(errno);
}

std::string FolderOf(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string BaseOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Whether `path` (followed if a symlink: /dev/stdout is one) exists and is not a regular file or a
// directory: a device, a FIFO or a socket, which are written through.
bool IsWrittenThrough(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

// A symlink's final target (the file to replace, or to create when the link dangles); other
// paths as they are. Each link is read in turn, a relative one against its own folder, so that a
// dangling link names the file it points at; a loop (a link to itself) is an error, as the
// kernel's own limit of links followed makes it.
std::string Resolve(const std::string& path) {
  constexpr int kMaxLinks = 40;  // the kernel's limit (ELOOP) for one path
  std::string at = path;
  for (int followed = 0;; ++followed) {
    struct stat st {};
    if (::lstat(at.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return at;
    if (followed == kMaxLinks) {
      throw Error(path + ": cannot write: too many levels of symbolic links (a link loop)");
    }
    std::vector<char> buf(static_cast<std::size_t>(std::max<off_t>(st.st_size, PATH_MAX)) + 1);
    const ssize_t n = ::readlink(at.c_str(), buf.data(), buf.size());
    if (n < 0 || static_cast<std::size_t>(n) == buf.size()) {
      throw Error(path + ": cannot write: cannot read the symlink (" + Reason() + ")");
    }
    std::string target(buf.data(), static_cast<std::size_t>(n));
    if (target.empty()) throw Error(path + ": cannot write: empty symlink");
    if (target[0] != '/') target = FolderOf(at) + "/" + target;
    at = target;
  }
}

void CheckFolder(const std::string& shown, const std::string& folder) {
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) {
    throw Error(shown + ": cannot write: folder " + folder + " does not exist");
  }
  if (!S_ISDIR(st.st_mode)) throw Error(shown + ": cannot write: " + folder + " is not a folder");
  if (::access(folder.c_str(), W_OK) != 0) {
    throw Error(shown + ": cannot write: folder " + folder + " is not writable (" + Reason() + ")");
  }
}

// Opens `path` for writing without blocking on a FIFO that has no reader (ENXIO), then makes
// the descriptor blocking again for the writes.
int OpenForWriting(const std::string& shown, const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_WRONLY | O_NONBLOCK | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == ENXIO) throw Error(shown + ": cannot write: no process is reading the FIFO");
    throw Error(shown + ": cannot open for writing (" + Reason() + ")");
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

// The writer's pid of a temp file's name after "TARGET.tmp.": "PID", or "PID.tmp.PID..." for the
// temp file of a writer that was itself given a temp path (a library's atomic write into a
// PendingFile's write_path()); 0 for any other name.
long TempWriterPid(const std::string& suffix) {
  const std::string nested = ".tmp.";
  std::size_t start = 0;
  long first = 0;
  while (true) {
    const std::size_t end = suffix.find(nested, start);
    const std::string pid = suffix.substr(start, end == std::string::npos ? end : end - start);
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) return 0;
    if (first == 0) first = std::strtol(pid.c_str(), nullptr, 10);
    if (end == std::string::npos) return first;
    start = end + nested.size();
  }
}

// Removes TARGET.tmp.PID files (and TARGET.tmp.PID.tmp.PID) of processes that no longer run
// (killed while writing).
void RemoveStaleTemps(const std::string& target) {
  const std::string prefix = BaseOf(target) + ".tmp.";
  const std::string folder = FolderOf(target);
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return;
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = TempWriterPid(name.substr(prefix.size()));
    if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      ::unlink((folder + "/" + name).c_str());
    }
  }
  ::closedir(dir);
}

// The temp files of this process's PendingFiles, for a signal handler to remove: fixed slots
// (a handler may not allocate), each free, being filled or holding a path.
constexpr int kTempSlots = 64;
enum : int { kSlotFree = 0, kSlotFilling = 1, kSlotHeld = 2 };
std::atomic<int> g_slot_state[kTempSlots];
char g_slot_path[kTempSlots][PATH_MAX + 1];

// The slot now holding `path`, or -1 (no slot free, or a path too long: that temp is then left
// for the next run to remove, as after a kill -9).
int HoldTemp(const std::string& path) {
  if (path.size() > PATH_MAX) return -1;
  for (int i = 0; i < kTempSlots; ++i) {
    int expected = kSlotFree;
    if (!g_slot_state[i].compare_exchange_strong(expected, kSlotFilling)) continue;
    std::memcpy(g_slot_path[i], path.c_str(), path.size() + 1);
    g_slot_state[i].store(kSlotHeld);
    return i;
  }
  return -1;
}

void ReleaseTemp(int slot) {
  if (slot >= 0) g_slot_state[slot].store(kSlotFree);
}

// Removes the temps held, then ends the process by the same signal, as it would have ended
// without the handler (the shell sees the same status). Only async-signal-safe calls.
extern "C" void RemoveTempsAndDie(int sig) {
  for (int i = 0; i < kTempSlots; ++i) {
    if (g_slot_state[i].load() == kSlotHeld) ::unlink(g_slot_path[i]);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

void RemoveTempFilesOnSignals() {
  // A signal the parent ignores (nohup's SIGHUP, a background job's SIGINT) stays ignored.
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
    struct sigaction act {};
    act.sa_handler = RemoveTempsAndDie;
    sigemptyset(&act.sa_mask);
    ::sigaction(sig, &act, nullptr);
  }
  // Past the file-size limit a write then fails with EFBIG, reported as any failed write,
  // instead of SIGXFSZ killing the process with its temp files left behind.
  ::signal(SIGXFSZ, SIG_IGN);
}

FileIdentity IdentifyFile(const std::string& path) {
  FileIdentity id;
  std::string target = path;
  try {
    target = Resolve(path);
  } catch (const Error&) {
    // A link loop names no file; compared by its spelling (never written: PendingFile refuses it).
  }
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    id.written_through = !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
    id.device = st.st_dev;
    id.inode = st.st_ino;
    return id;
  }
  std::string trimmed = target;
  while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
  if (::stat(FolderOf(trimmed).c_str(), &st) == 0) {
    id.device = st.st_dev;
    id.inode = st.st_ino;
    id.name = BaseOf(trimmed);
    return id;
  }
  // Neither it nor its folder exists (a folder the run makes): its absolute spelling.
  char cwd[PATH_MAX + 1];
  id.name = trimmed[0] == '/' || ::getcwd(cwd, sizeof cwd) == nullptr
                ? trimmed
                : std::string(cwd) + "/" + trimmed;
  return id;
}

void CheckWritable(const std::string& path) {
  const std::string target = IsWrittenThrough(path) ? path : Resolve(path);
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw Error(path + ": cannot write: is a directory");
    if (S_ISFIFO(st.st_mode)) {
      ::close(OpenForWriting(path, target, 0));  // fails when nothing reads it
      return;
    }
    if (!S_ISREG(st.st_mode)) {
      if (::access(target.c_str(), W_OK) != 0) {
        throw Error(path + ": cannot write (" + Reason() + ")");
      }
      return;
    }
  }
  CheckFolder(path, FolderOf(target));
}

void CheckWritableFolder(const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw Error(dir + ": cannot write: not a folder");
    if (::access(dir.c_str(), W_OK) != 0) {
      throw Error(dir + ": cannot write: folder not writable (" + Reason() + ")");
    }
    return;
  }
  std::string trimmed = dir;
  while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
  CheckFolder(dir, FolderOf(trimmed));
}

PendingFile::PendingFile(const std::string& path) : path_(path), through_(IsWrittenThrough(path)) {
  CheckWritable(path);
  target_ = through_ ? path : Resolve(path);
  if (through_) {
    write_path_ = path;
    return;
  }
  RemoveStaleTemps(target_);
  // The pid keeps two processes writing the same target from sharing a temp file, and tells a
  // later run whether the temp file's writer is gone.
  write_path_ = target_ + ".tmp." + std::to_string(::getpid());
  slot_ = HoldTemp(write_path_);
  try {
    const int fd = OpenForWriting(path_, write_path_, O_CREAT | O_TRUNC);
    ::close(fd);
  } catch (...) {
    ReleaseTemp(slot_);
    throw;
  }
}

PendingFile::~PendingFile() {
  if (!done_ && !through_) ::unlink(write_path_.c_str());
  ReleaseTemp(slot_);
}

void PendingFile::Write(const std::string& content) {
  const int fd = OpenForWriting(path_, write_path_, through_ ? 0 : O_TRUNC);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? Reason() : "nothing written";
      ::close(fd);
      throw Error(path_ + ": write failed (" + why + ")");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (!through_ && ::fsync(fd) != 0) {
    const std::string why = Reason();
    ::close(fd);
    throw Error(path_ + ": write failed (" + why + ")");
  }
  if (::close(fd) != 0) throw Error(path_ + ": write failed (" + Reason() + ")");
}

void PendingFile::Sync() const {
  if (through_) return;
  // What a library wrote through its own stream: reopened, so that it reaches the disk before the
  // rename makes it the target (else a crash could leave an empty file under the final name).
  const int fd = ::open(write_path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = Reason();
    if (fd >= 0) ::close(fd);
    throw Error(path_ + ": write failed (" + why + ")");
  }
  ::close(fd);
}

void PendingFile::Rename() {
  if (through_) {
    done_ = true;
    return;
  }
  if (std::rename(write_path_.c_str(), target_.c_str()) != 0) {
    throw Error(path_ + ": cannot replace the file (" + Reason() + ")");
  }
  done_ = true;
  ReleaseTemp(slot_);
  slot_ = -1;
  // The rename itself reaches the disk with the folder's entry.
  const int dir = ::open(FolderOf(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

void PendingFile::Commit() {
  Sync();
  Rename();
}

void PendingFile::CommitAll(const std::vector<PendingFile*>& files) {
  for (const PendingFile* f : files) f->Sync();
  for (PendingFile* f : files) f->Rename();
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  PendingFile file(path);
  file.Write(content);
  file.Commit();
}

std::string ReadWholeFile(const std::string& path) {
  RequireRegularFile(path, "file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  return ss.str();
}

}  // namespace fp
