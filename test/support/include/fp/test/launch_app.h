// Running a tool (an App of libfp/tools) on a command line in-process: for the tools' tests.
#pragma once

#include <string>
#include <vector>

#include "fp/tools/app.h"

namespace fp::test {

/// How a launch ended: the exit status and what the tool wrote to stderr.
struct LaunchOutcome {
  int status;
  std::string err;
};

/// RunApp on the command line `app.name() args...`, stderr captured.
LaunchOutcome Launch(App& app, std::vector<std::string> args);

}  // namespace fp::test
