// Writing output files so that nothing already saved is lost. A regular file (or a new one) is
// written to a temporary file beside it, flushed to disk (fsync) and renamed over the target
// only once complete; anything else the user names — a device (/dev/null, /dev/full), a FIFO,
// /dev/stdout — is written through, because renaming a file over it would replace the device
// node or the symlink instead of writing to it. A symlink is followed: its target is replaced
// (made, when the link dangles; a link loop is an error). Temp files are "TARGET.tmp.PID"; one
// whose process is gone (killed) is removed the next time the same target is written, so a kill -9
// leaves no temp file behind for good.
#pragma once

#include <string>
#include <vector>

namespace fp {

/// Makes a signal that ends the process (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE; those the
/// parent ignores stay ignored) first remove the temp files of its uncommitted PendingFiles,
/// then end it by that signal as before; and ignores SIGXFSZ, so that a write past the
/// file-size limit (ulimit -f) fails with EFBIG and is reported as any failed write. The tools
/// call it before anything else.
void RemoveTempFilesOnSignals();

/// Which file a path names, to tell when two paths are one file whatever their spelling (hard
/// links, symlinks, "./a" and "a"): the device and inode of what it names (a symlink followed
/// to its final target), or, for a file not there yet, those of its folder and its name.
struct FileIdentity {
  unsigned long long device = 0;
  unsigned long long inode = 0;
  std::string name;              ///< a file not there yet: its name in that folder
  bool written_through = false;  ///< a device, FIFO or socket (PendingFile writes through it)
  bool operator==(const FileIdentity& o) const {
    return device == o.device && inode == o.inode && name == o.name;
  }
};
FileIdentity IdentifyFile(const std::string& path);

/// Throws fp::Error "PATH: cannot write ...: REASON" unless `path` can be written: its folder
/// exists and is writable, and it is not a directory (a FIFO must have a reader). For checking
/// every output before a long run starts.
void CheckWritable(const std::string& path);

/// The same for an output folder that the run may create: `dir` is a writable folder, or does
/// not exist and its parent is a writable folder.
void CheckWritableFolder(const std::string& dir);

/// One output being written: write to write_path() (or use Write), then Commit(). Until then
/// the target keeps its old content; a PendingFile destroyed uncommitted removes its temp file.
class PendingFile {
 public:
  /// Checks the target (CheckWritable), removes its stale temps and creates the temp file.
  explicit PendingFile(const std::string& path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  /// The target as the user named it.
  const std::string& path() const { return path_; }
  /// Where the content goes: the temp file, or the target itself when it is written through.
  const std::string& write_path() const { return write_path_; }
  /// Writes all of `content` to write_path() (replacing what it holds), every write and the
  /// close checked; throws fp::Error "PATH: write failed (REASON)".
  void Write(const std::string& content);
  /// fsync, then rename over the target (and fsync its folder); nothing for a write-through.
  void Commit();

  /// Commits several outputs of one run together: all are flushed to disk first, then renamed,
  /// so that a failure (a full disk) commits none of them.
  static void CommitAll(const std::vector<PendingFile*>& files);

 private:
  void Sync() const;
  void Rename();
  std::string path_;        // as named
  std::string target_;      // the symlink's target, else path_
  std::string write_path_;  // temp, or target_ when written through
  bool through_ = false;
  bool done_ = false;
  int slot_ = -1;  // where a signal handler finds the temp file (RemoveTempFilesOnSignals)
};

/// Writes `content` to `path` atomically (PendingFile). Throws fp::Error naming the path when
/// the folder is missing or the write fails; the previous file at `path`, if any, is then left
/// untouched.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// Reads a whole file; throws fp::Error naming the path when it is not a regular file or cannot
/// be read.
std::string ReadWholeFile(const std::string& path);

}  // namespace fp
