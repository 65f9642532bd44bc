// The frame of every command-line tool, after MRPT's apps: a tool is an App whose constructor
// declares its options, Initialize(argc, argv) parses them and Run() does the job. RunApp is
// the one place that maps what happened to an exit status and one line on stderr, so every
// tool behaves alike and tests reach the argument handling, the errors and the run.
#pragma once
#include <mrpt/3rdparty/tclap/CmdLine.h>

#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fp/common/error.h"

namespace fp {

/// A malformed command line (unknown option, missing or malformed value): exit status 2.
class UsageError : public Error {
 public:
  using Error::Error;
};

/// Exit statuses of the tools.
inline constexpr int kExitOk = 0;       ///< done, or --help / --version shown
inline constexpr int kExitFailure = 1;  ///< bad input or a failed run (fp::Error and others)
inline constexpr int kExitUsage = 2;    ///< malformed command line (fp::UsageError)

class App {
 public:
  /// `name` starts every message of the tool; `description` heads its --help.
  App(std::string name, const std::string& description);
  virtual ~App();
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  /// Parses the command line. False when there is nothing to run (--help or --version was
  /// printed). Throws UsageError for a malformed command line, naming the option.
  bool Initialize(int argc, const char* const* argv);
  /// The job. Throws fp::Error for bad input; what it has written before stays intact.
  virtual void Run() = 0;

  const std::string& name() const { return name_; }

 protected:
  TCLAP::CmdLine& cmd() { return cmd_; }
  /// A short letter this tool once had with a meaning that the option scheme (docs/tools.md "Option
  /// letters") gives another: on the command line it is a UsageError that says `hint` (the new
  /// spelling), never read as something else. Not shown by --help.
  void RetireLetter(char letter, std::string hint);
  /// The command line that --help shows last, as the tool's page (apps/<tool>/README.md,
  /// "Example") runs it.
  void SetExample(std::string command_line);
  /// A long option renamed: `--old_name` keeps working as `--new_name`.
  void KeepOldName(const std::string& old_name, const std::string& new_name);

 private:
  class Output;  // TCLAP's output, which records a parse failure instead of printing it
  // The command line (without the program name) with old names made new. Throws UsageError
  // for the first retired letter in option position (not the value of an option).
  std::vector<std::string> SpelledAsToday(std::vector<std::string> args);

  std::string name_;
  std::unique_ptr<Output> output_;
  TCLAP::CmdLine cmd_;
  std::map<char, std::string> retired_;         // letter -> hint at its new spelling
  std::map<std::string, std::string> renamed_;  // --old -> --new
};

/// An option that names a file, as given: {"--json", "report.json"}. An output may name the
/// file of the input option `updates` (topo-slam's --map-out on its --map-in: that input is read
/// whole before the run, and the output is its new version).
struct FileOption {
  std::string option;
  std::string path;
  std::string updates;
};

/// Throws UsageError "OPTION PATH and OTHER PATH2 are one file (...)" when an output is also an
/// input or two outputs are one file, told by identity (IdentifyFile: device and inode,
/// symlinks followed), not by spelling; empty paths and outputs written through (a device, a
/// FIFO) are not compared. Called before any work, so nothing is read or written then.
void RefuseSameFiles(const std::vector<FileOption>& inputs, const std::vector<FileOption>& outputs);

/// Throws UsageError "OPTION VALUE: must be WHAT" unless `ok` (VALUE as given to printf's %g):
/// a number on the command line out of its range, found before any work.
void RequireOption(bool ok, const std::string& option, double value, const std::string& what);

/// Throws UsageError "OPTION: an empty path" for an empty path given to `option`.
void RequirePath(const std::string& option, const std::string& path);

/// A known-heading window given in degrees (`option`, e.g. "--heading-window", names it in the
/// error; heading_window.h): in radians, or a UsageError when it is not within [0, 180].
double HeadingWindowRadians(const std::string& option, double degrees);

/// Whether progress lines (rewritten in place with '\r') are shown: only when stderr is a
/// terminal, since in a log file they would pile up into one long line.
bool ShowProgress();

/// Initialize, then Run: kExitOk, kExitUsage for a UsageError, kExitFailure for any other
/// exception, with one line "NAME: reason" on `err`.
int RunApp(App& app, int argc, const char* const* argv, std::ostream& err);
/// The same on std::cerr, for a tool's main: first RemoveTempFilesOnSignals (atomic_file.h),
/// so that a signal that ends the tool leaves no temp file, and a write past the file-size
/// limit is a failed write (exit 1), not a death by SIGXFSZ.
int RunApp(App& app, int argc, const char* const* argv);

}  // namespace fp
