#include "fp/tools/app.h"

#include <unistd.h>

#include <iostream>
#include <optional>
#include <vector>

#include "fp/common/error_text.h"

namespace fp {

class App::Output : public TCLAP::StdOutput {
 public:
  // TCLAP calls this inside CmdLine::parse, which then returns false, as it does after --help:
  // the message is kept so that Initialize can tell the two apart.
  void failure(TCLAP::CmdLineInterface&, TCLAP::ArgException& e) override {
    // argId() is " " when the error names no argument, else "Argument: -k (--top)".
    message = e.argId() == " " ? e.error() : e.argId() + ": " + e.error();
  }
  std::optional<std::string> message;
};

App::App(std::string name, const std::string& description)
    : name_(std::move(name)), output_(std::make_unique<Output>()), cmd_(description, ' ', "0.1") {
  // CmdLine owns the StdOutput it made only until another output is set.
  delete cmd_.getOutput();
  cmd_.setOutput(output_.get());
}

App::~App() = default;

bool App::Initialize(int argc, const char* const* argv) {
  // TCLAP's parse takes a non-const array of pointers.
  std::vector<const char*> args(argv, argv + argc);
  const bool parsed = cmd_.parse(argc, args.data());
  if (output_->message) throw UsageError(*output_->message + " (see " + name_ + " --help)");
  return parsed;
}

bool ShowProgress() {
  return ::isatty(STDERR_FILENO) == 1;
}

int RunApp(App& app, int argc, const char* const* argv, std::ostream& err) {
  try {
    if (!app.Initialize(argc, argv)) return kExitOk;
    app.Run();
    return kExitOk;
  } catch (const UsageError& e) {
    err << app.name() << ": " << OneLineMessage(e.what()) << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    err << app.name() << ": " << OneLineMessage(e.what()) << "\n";
    return kExitFailure;
  }
}

int RunApp(App& app, int argc, const char* const* argv) {
  return RunApp(app, argc, argv, std::cerr);
}

}  // namespace fp
