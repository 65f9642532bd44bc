#include "fp/test/launch_app.h"

#include <sstream>

namespace fp::test {

LaunchOutcome Launch(App& app, std::vector<std::string> args) {
  args.insert(args.begin(), app.name());
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream err;
  const int status = RunApp(app, static_cast<int>(argv.size()), argv.data(), err);
  return {status, err.str()};
}

}  // namespace fp::test
