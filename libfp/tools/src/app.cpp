#include "fp/tools/app.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <list>
#include <map>
#include <new>
#include <optional>
#include <sstream>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/common/error_text.h"

namespace fp {

class App::Output : public TCLAP::StdOutput {
 public:
  // TCLAP calls this inside CmdLine::parse, which then returns false, as it does after --help:
  // the message is kept so that Initialize can tell the two apart.
  void failure(TCLAP::CmdLineInterface& c, TCLAP::ArgException& e) override {
    // argId() is " " when the error names no argument, else "Argument: -k (--top)".
    message = e.argId() == " " ? e.error() : e.argId() + ": " + e.error();
    // TCLAP's own text for a required option left out names none: name the first one missing.
    if (e.error() == "One or more required arguments missing!") {
      const std::string missing = FirstMissing(c);
      if (!missing.empty()) message = "missing required option " + missing;
    }
  }
  std::optional<std::string> message;

  // --help: the usage line, the description, the required options first and marked as such,
  // then the others in the order they were declared (TCLAP's own lists them last declared
  // first), each with its default where it has one, and the example command line last.
  void usage(TCLAP::CmdLineInterface& c) override {
    std::ostream& os = std::cout;
    const std::vector<TCLAP::Arg*> args = Declared(c);
    std::string line = name;
    for (const TCLAP::Arg* a : args) {
      if (!a->isRequired()) continue;
      const std::vector<TCLAP::Arg*> group = XorGroup(c, a);
      if (group.empty()) {
        line += " " + a->shortID();
      } else if (group.front() == a) {
        std::string one_of;
        for (const TCLAP::Arg* g : group) one_of += (one_of.empty() ? "" : " | ") + g->shortID();
        line += " {" + one_of + "}";
      }
    }
    os << "\nUSAGE:\n\n";
    spacePrint(os, line + " [OPTIONS]", 75, 3, 3);
    os << "\nWhere:\n\n";
    spacePrint(os, c.getMessage(), 75, 3, 0);
    // A tool whose inputs are one of several (fp-eval) has no required option.
    if (std::any_of(args.begin(), args.end(),
                    [](const TCLAP::Arg* a) { return a->isRequired(); })) {
      os << "\nRequired:\n\n";
      for (const TCLAP::Arg* a : args) {
        if (a->isRequired()) Print(os, c, *a);
      }
    } else {
      os << "\n";
    }
    os << "Options:\n\n";
    for (const TCLAP::Arg* a : args) {
      if (!a->isRequired()) Print(os, c, *a);
    }
    if (!example.empty()) {
      // On one line, to be copied whole.
      os << "Example (apps/" << name << "/README.md \"Example\" makes its inputs):\n\n   "
         << example << "\n";
    }
    os << std::endl;
  }

  // Each option's default as declared, set before the command line is parsed (options given
  // before --help must not show as defaults); none for an empty text, a switch, or an option
  // whose own text tells where its default lives.
  void RecordDefaults(TCLAP::CmdLineInterface& c) {
    for (TCLAP::Arg* a : c.getArgList()) {
      const std::string text = Default(a);
      if (!text.empty() && a->getDescription().find("default") == std::string::npos) {
        defaults[a] = text;
      }
    }
  }

  std::string name;     // the tool's, not argv[0]
  std::string example;  // SetExample's
  std::map<const TCLAP::Arg*, std::string> defaults;

 private:
  template <typename T>
  static bool NumberDefault(TCLAP::Arg* a, std::string& text) {
    auto* v = dynamic_cast<TCLAP::ValueArg<T>*>(a);
    if (v == nullptr) return false;
    std::ostringstream out;
    out << v->getValue();
    text = out.str();
    return true;
  }
  static std::string Default(TCLAP::Arg* a) {
    if (auto* s = dynamic_cast<TCLAP::ValueArg<std::string>*>(a)) return s->getValue();
    std::string text;
    if (NumberDefault<double>(a, text) || NumberDefault<int>(a, text) ||
        NumberDefault<long long>(a, text) || NumberDefault<unsigned>(a, text)) {
      return text;
    }
    return "";
  }

  // The options in the order they were declared, TCLAP's own (--, --version, --help) last.
  static std::vector<TCLAP::Arg*> Declared(TCLAP::CmdLineInterface& c) {
    const std::list<TCLAP::Arg*>& list = c.getArgList();  // the last declared first
    std::vector<TCLAP::Arg*> own, tclap;
    for (auto it = list.rbegin(); it != list.rend(); ++it) {
      const std::string& n = (*it)->getName();
      const bool builtin = n == "help" || n == "version" || n == TCLAP::Arg::ignoreNameString();
      (builtin ? tclap : own).push_back(*it);
    }
    own.insert(own.end(), tclap.begin(), tclap.end());
    return own;
  }

  // The options of which one is required together with `a`; empty when `a` stands alone.
  static std::vector<TCLAP::Arg*> XorGroup(TCLAP::CmdLineInterface& c, const TCLAP::Arg* a) {
    for (const std::vector<TCLAP::Arg*>& group : c.getXorHandler().getXorList()) {
      if (std::find(group.begin(), group.end(), a) != group.end()) return group;
    }
    return {};
  }

  void Print(std::ostream& os, TCLAP::CmdLineInterface& c, const TCLAP::Arg& a) {
    std::string text = a.getDescription();
    // TCLAP starts a required option's text with "(required)  " or "(OR required)  ".
    if (a.isRequired() && text.rfind("(", 0) == 0) {
      const std::size_t end = text.find(")  ");
      if (end != std::string::npos) text.erase(0, end + 3);
    }
    if (a.isRequired()) {
      std::string others;
      for (const TCLAP::Arg* g : XorGroup(c, &a)) {
        if (g != &a) others += (others.empty() ? "" : " or ") + Spelling(*g);
      }
      text = (others.empty() ? "(required)  " : "(required, or instead " + others + ")  ") + text;
    }
    const auto d = defaults.find(&a);
    if (d != defaults.end()) text += " (default: " + d->second + ")";
    spacePrint(os, a.longID(), 75, 3, 3);
    spacePrint(os, text, 75, 5, 0);
    os << "\n";
  }

  // "--out-dir (-d)" (or "--map-in" for an option without a letter).
  static std::string Spelling(const TCLAP::Arg& a) {
    return "--" + a.getName() + (a.getFlag().empty() ? "" : " (-" + a.getFlag() + ")");
  }
  // The first required option not given, in declaration order ("--input (-i) or --images" for
  // options of which one is required); empty when none is missing.
  static std::string FirstMissing(TCLAP::CmdLineInterface& c) {
    TCLAP::XorHandler& xors = c.getXorHandler();
    const std::list<TCLAP::Arg*>& args = c.getArgList();  // the last declared first
    for (auto it = args.rbegin(); it != args.rend(); ++it) {
      const TCLAP::Arg* a = *it;
      if (!a->isRequired() || a->isSet()) continue;
      if (!xors.contains(a)) return Spelling(*a);
      for (const std::vector<TCLAP::Arg*>& group : xors.getXorList()) {
        if (std::find(group.begin(), group.end(), a) == group.end()) continue;
        std::string names;
        for (std::size_t i = 0; i < group.size(); ++i) {
          names += (i == 0 ? "" : " or ") + Spelling(*group[i]);
        }
        return names;
      }
    }
    return "";
  }
};

App::App(std::string name, const std::string& description)
    : name_(std::move(name)), output_(std::make_unique<Output>()), cmd_(description, ' ', "0.1") {
  // CmdLine owns the StdOutput it made only until another output is set.
  delete cmd_.getOutput();
  cmd_.setOutput(output_.get());
  output_->name = name_;
}

App::~App() = default;

void App::RetireLetter(char letter, std::string hint) {
  retired_[letter] = std::move(hint);
}

void App::SetExample(std::string command_line) {
  output_->example = std::move(command_line);
}

void App::KeepOldName(const std::string& old_name, const std::string& new_name) {
  renamed_["--" + old_name] = "--" + new_name;
}

std::vector<std::string> App::SpelledAsToday(std::vector<std::string> args) {
  const std::list<TCLAP::Arg*>& known = cmd_.getArgList();
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string& a = args[i];
    if (a == "--") break;  // TCLAP's end of options: the rest is not read as options
    if (a.size() == 2 && a[0] == '-') {
      const auto old = retired_.find(a[1]);
      if (old != retired_.end()) {
        throw UsageError(a + ": no longer an option of " + name_ +
                         " (a letter means one thing in every tool, README \"Option "
                         "letters\"); " +
                         old->second);
      }
    }
    const auto renamed = renamed_.find(a);
    if (renamed != renamed_.end()) a = renamed->second;
    // The value of an option that takes one is not an option, even if it looks like one.
    const bool takes_value = std::any_of(known.begin(), known.end(), [&a](const TCLAP::Arg* arg) {
      return arg->isValueRequired() && arg->argMatches(a);
    });
    if (takes_value) ++i;
  }
  return args;
}

bool App::Initialize(int argc, const char* const* argv) {
  std::vector<std::string> given;
  for (int i = 1; i < argc; ++i) given.emplace_back(argv[i]);
  const std::vector<std::string> today = SpelledAsToday(std::move(given));
  // TCLAP's parse takes an array of C strings, the program name first.
  std::vector<const char*> args = {argc > 0 ? argv[0] : name_.c_str()};
  for (const std::string& a : today) args.push_back(a.c_str());
  output_->RecordDefaults(cmd_);
  const bool parsed = cmd_.parse(static_cast<int>(args.size()), args.data());
  if (output_->message) throw UsageError(*output_->message + " (see " + name_ + " --help)");
  return parsed;
}

namespace {

std::string Number(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

}  // namespace

void RefuseSameFiles(const std::vector<FileOption>& inputs,
                     const std::vector<FileOption>& outputs) {
  std::vector<std::pair<const FileOption*, FileIdentity>> seen;
  for (const FileOption& in : inputs) {
    if (!in.path.empty()) seen.emplace_back(&in, IdentifyFile(in.path));
  }
  const std::size_t input_count = seen.size();
  for (const FileOption& out : outputs) {
    if (out.path.empty()) continue;
    const FileIdentity id = IdentifyFile(out.path);
    if (id.written_through) continue;
    for (std::size_t k = 0; k < seen.size(); ++k) {
      if (!(seen[k].second == id)) continue;
      const FileOption& other = *seen[k].first;
      const bool is_input = k < input_count;
      if (is_input && !out.updates.empty() && out.updates == other.option) continue;
      throw UsageError(out.option + " " + out.path + " and " + other.option + " " + other.path +
                       " are one file: " +
                       (is_input ? "an output never replaces an input of the same run"
                                 : "two outputs of one run cannot share a file"));
    }
    seen.emplace_back(&out, id);
  }
}

void RequireOption(bool ok, const std::string& option, double value, const std::string& what) {
  if (!ok) throw UsageError(option + " " + Number(value) + ": must be " + what);
}

void RequirePath(const std::string& option, const std::string& path) {
  if (path.empty()) throw UsageError(option + ": an empty path");
}

double HeadingWindowRadians(const std::string& option, double degrees) {
  if (!(degrees >= 0.0 && degrees <= 180.0)) {
    char text[64];
    std::snprintf(text, sizeof(text), "%g", degrees);
    throw UsageError(option + " " + text + ": must be between 0 and 180 degrees");
  }
  return degrees * M_PI / 180.0;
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
  } catch (const std::bad_alloc&) {
    // What asked is not known here; the caps (docs/tools.md "Exit statuses and limits") name it
    // where a size is set. Still one line and exit 1, never "std::bad_alloc" alone.
    err << app.name()
        << ": out of memory: an input or a config value asks for more than this machine has "
           "(README \"Exit statuses and limits\" lists the caps)\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    err << app.name() << ": " << OneLineMessage(e.what()) << "\n";
    return kExitFailure;
  }
}

int RunApp(App& app, int argc, const char* const* argv) {
  RemoveTempFilesOnSignals();
  return RunApp(app, argc, argv, std::cerr);
}

}  // namespace fp
