/* A test-only LD_PRELOAD shim that injects faults into the writes of a tool (issue 17, "Faults"):
 * the tools' own writes, zlib's (fp-simulate's gzip rawlog) and libstdc++'s (MRPT's files) all
 * reach the disk through write/writev, fsync/fdatasync, close and rename, which this library
 * interposes. Only calls on regular files count (not the pipes of stdout and stderr), and only
 * the closes of files opened for writing. Driven by
 * the environment:
 *
 *   FP_FAULT_CALL    write (default; writev counts as a write), fsync (fdatasync too), close or
 *                    rename: the call to act on
 *   FP_FAULT_AT      N >= 1: act on the N-th such call and, for "fail", on every later one (a
 *                    full disk stays full)
 *   FP_FAULT_ACTION  fail (default): the call fails with FP_FAULT_ERRNO and does nothing;
 *                    pause: touch the file FP_FAULT_READY, sleep FP_FAULT_PAUSE_S seconds
 *                    (default 60), then do the call (a kill -9 in that sleep lands inside the
 *                    write window)
 *   FP_FAULT_ONCE    1: "fail" acts on the N-th call only (a transient I/O error)
 *   FP_FAULT_ERRNO   ENOSPC (default) or EIO
 *   FP_FAULT_COUNTS  a file to which the counts of the four calls are written at exit
 *                    ("write W fsync F close C rename R"), to aim FP_FAULT_AT at the last one
 *
 * Standard C and POSIX only; nothing is done when FP_FAULT_AT and FP_FAULT_COUNTS are unset. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <time.h>
#include <unistd.h>

enum Call { kWrite, kFsync, kClose, kRename, kCalls };
static const char* const kCallNames[kCalls] = {"write", "fsync", "close", "rename"};

static long g_counts[kCalls];

/* The next definition of a libc function (the real one), looked up once. dlsym returns an
 * object pointer; memcpy turns it into a function pointer without ISO C's forbidden cast. */
static void* Next(const char* name) {
  return dlsym(RTLD_NEXT, name);
}
typedef int (*OpenFn)(const char*, int, ...);
typedef int (*FdFn)(int);
typedef ssize_t (*WriteFn)(int, const void*, size_t);
typedef ssize_t (*WritevFn)(int, const struct iovec*, int);
typedef int (*RenameFn)(const char*, const char*);
#define REAL(type, name, var)      \
  static type var;                 \
  if (!var) {                      \
    void* p = Next(name);          \
    memcpy(&var, &p, sizeof(var)); \
  }

static int IsRegularFile(int fd) {
  struct stat st;
  return fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
}

/* Opened for writing: the closes that end a write (an input's close is not one). */
static int IsWritable(int fd) {
  const int flags = fcntl(fd, F_GETFL);
  return flags >= 0 && (flags & O_ACCMODE) != O_RDONLY;
}

static void SleepSeconds(double s) {
  struct timespec t;
  t.tv_sec = (time_t)s;
  t.tv_nsec = (long)((s - (double)t.tv_sec) * 1e9);
  while (nanosleep(&t, &t) != 0 && errno == EINTR) {
  }
}

/* Counts a call of `kind` and says whether it fails (errno set): after the pause, if any. */
static int Faulted(enum Call kind) {
  const long n = ++g_counts[kind];
  const char* at_text = getenv("FP_FAULT_AT");
  const char* call = getenv("FP_FAULT_CALL");
  if (!at_text || strcmp(call ? call : "write", kCallNames[kind]) != 0) return 0;
  const long at = strtol(at_text, NULL, 10);
  if (at < 1 || n < at) return 0;
  const char* action = getenv("FP_FAULT_ACTION");
  if (action && strcmp(action, "pause") == 0) {
    if (n != at) return 0;
    const char* ready = getenv("FP_FAULT_READY");
    if (ready) {
      REAL(OpenFn, "open", real_open);
      REAL(FdFn, "close", real_close);
      const int fd = real_open(ready, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      if (fd >= 0) real_close(fd);
    }
    const char* seconds = getenv("FP_FAULT_PAUSE_S");
    SleepSeconds(seconds ? strtod(seconds, NULL) : 60.0);
    return 0;
  }
  const char* once = getenv("FP_FAULT_ONCE");
  if (n != at && once && strcmp(once, "1") == 0) return 0;
  const char* code = getenv("FP_FAULT_ERRNO");
  errno = code && strcmp(code, "EIO") == 0 ? EIO : ENOSPC;
  return 1;
}

ssize_t write(int fd, const void* buffer, size_t count) {
  REAL(WriteFn, "write", real_write);
  if (IsRegularFile(fd) && Faulted(kWrite)) return -1;
  return real_write(fd, buffer, count);
}

ssize_t writev(int fd, const struct iovec* iov, int iovcnt) {
  REAL(WritevFn, "writev", real_writev);
  if (IsRegularFile(fd) && Faulted(kWrite)) return -1;
  return real_writev(fd, iov, iovcnt);
}

int fsync(int fd) {
  REAL(FdFn, "fsync", real_fsync);
  if (IsRegularFile(fd) && Faulted(kFsync)) return -1;
  return real_fsync(fd);
}

int fdatasync(int fd) {
  REAL(FdFn, "fdatasync", real_fdatasync);
  if (IsRegularFile(fd) && Faulted(kFsync)) return -1;
  return real_fdatasync(fd);
}

/* A failed close still closes the descriptor (as Linux does on EIO): the fault is in the
 * status only, as with NFS or a full disk at the last flush. */
int close(int fd) {
  REAL(FdFn, "close", real_close);
  const int counted = IsRegularFile(fd) && IsWritable(fd) && Faulted(kClose);
  const int saved = errno;
  const int r = real_close(fd);
  if (counted) {
    errno = saved;
    return -1;
  }
  return r;
}

int rename(const char* from, const char* to) {
  REAL(RenameFn, "rename", real_rename);
  if (Faulted(kRename)) return -1;
  return real_rename(from, to);
}

__attribute__((destructor)) static void WriteCounts(void) {
  const char* path = getenv("FP_FAULT_COUNTS");
  if (!path) return;
  FILE* f = fopen(path, "w");
  if (!f) return;
  fprintf(f, "write %ld fsync %ld close %ld rename %ld\n", g_counts[kWrite], g_counts[kFsync],
          g_counts[kClose], g_counts[kRename]);
  fclose(f);
}
