#include "fp/common/ini_schema.h"

#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/system/filesystem.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <vector>

#include "fp/common/atomic_file.h"
#include "fp/common/error.h"
#include "fp/common/input_file.h"

namespace fp {
namespace {

// MRPT's CConfigFile reads anything: binary bytes, or keys before the first [section] (which it
// files under the section "" that no loader asks for), so a PNG or a .fp given as -c would be a
// config of defaults. The file must look like an INI before MRPT parses it.
void CheckIniText(const std::string& text, const std::string& path) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      throw Error(path + ": not an INI file (binary content at byte " + std::to_string(i) + ")");
    }
  }
  bool in_section = false;
  std::size_t number = 0, start = 0;
  // MRPT keeps the last of a key given twice (and merges a section given twice) without a word:
  // a file that says two things is refused, naming both lines. Names compare as MRPT reads
  // them, without regard to case.
  const auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  std::map<std::string, std::size_t> section_lines, key_lines;
  std::string section;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    ++number;
    const auto a = line.find_first_not_of(" \t\r");
    if (a == std::string::npos) continue;
    line = line.substr(a, line.find_last_not_of(" \t\r") - a + 1);
    if (line[0] == '#' || line[0] == ';' || line.rfind("//", 0) == 0) continue;
    if (line[0] == '[') {
      if (line.back() != ']' || line.size() < 3) {
        throw ParseError(path, number, "not an INI file: malformed section header '" + line + "'");
      }
      in_section = true;
      section = line.substr(1, line.size() - 2);
      const auto a = section.find_first_not_of(" \t"), b = section.find_last_not_of(" \t");
      section = a == std::string::npos ? "" : section.substr(a, b - a + 1);
      const auto [first, fresh] = section_lines.emplace(lower(section), number);
      if (!fresh) {
        throw ParseError(path, number,
                         "section [" + section + "] given again (first on line " +
                             std::to_string(first->second) + "): one [" + section + "] per file");
      }
      key_lines.clear();
      continue;
    }
    if (line.find('=') == std::string::npos) {
      throw ParseError(path, number,
                       "not an INI file: expected '[section]' or 'key = value', found '" +
                           line.substr(0, 60) + "'");
    }
    if (!in_section) {
      throw ParseError(
          path, number,
          "not an INI file: key before the first [section] ('" + line.substr(0, 60) + "')");
    }
    std::string key = line.substr(0, line.find('='));
    key = key.substr(0, key.find_last_not_of(" \t") + 1);
    const auto [first, fresh] = key_lines.emplace(lower(key), number);
    if (!fresh) {
      throw ParseError(path, number,
                       "[" + section + "] " + key + " given again (first on line " +
                           std::to_string(first->second) + "): which value is meant?");
    }
  }
}

}  // namespace

void CheckKnownKeys(const mrpt::config::CConfigFileBase& ini, const std::string& defaults,
                    const std::string& path) {
  mrpt::config::CConfigFileMemory known;
  known.setContent(defaults);
  std::vector<std::string> sections;
  ini.getAllSections(sections);
  for (const std::string& section : sections) {
    if (section.empty()) continue;
    if (!known.sectionExists(section)) {
      throw Error(path + ": unknown section [" + section + "]");
    }
    std::vector<std::string> keys, known_keys;
    ini.getAllKeys(section, keys);
    known.getAllKeys(section, known_keys);
    for (const std::string& key : keys) {
      if (std::find(known_keys.begin(), known_keys.end(), key) == known_keys.end()) {
        throw Error(path + ": [" + section + "] has no key '" + key + "' (a typo?)");
      }
    }
  }
}

void ReadConfigFile(const std::string& path, const std::string& defaults,
                    const std::function<void(const mrpt::config::CConfigFileBase&)>& load) {
  RequireRegularFile(path, "config file");
  CheckIniText(ReadWholeFile(path), path);
  try {
    mrpt::config::CConfigFile ini(path);
    CheckKnownKeys(ini, defaults, path);
    load(ini);
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) throw;  // already names the file
    throw Error(path + ": " + what);
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read config: " + e.what());
  }
}

}  // namespace fp
