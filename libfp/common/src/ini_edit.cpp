#include "fp/common/ini_edit.h"

#include <cstddef>
#include <functional>
#include <map>
#include <set>

namespace fp {
namespace {

struct Line {
  std::string text;  // without '\n' (a trailing '\r' kept)
  bool newline = true;
};

std::vector<Line> SplitLines(const std::string& text) {
  std::vector<Line> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      out.push_back({text.substr(start), false});
      break;
    }
    out.push_back({text.substr(start, end - start), true});
    start = end + 1;
  }
  return out;
}

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

bool IsComment(const std::string& trimmed) {
  return trimmed.empty() || trimmed[0] == '#' || trimmed[0] == ';' || trimmed.rfind("//", 0) == 0;
}

// The section a header line opens, or false when the line is not a header.
bool SectionOf(const std::string& trimmed, std::string& section) {
  if (trimmed.size() < 2 || trimmed.front() != '[' || trimmed.back() != ']') return false;
  section = Trim(trimmed.substr(1, trimmed.size() - 2));
  return true;
}

// The key of a "key = value" line, or false.
bool KeyOf(const std::string& trimmed, std::string& key) {
  if (IsComment(trimmed)) return false;
  const auto eq = trimmed.find('=');
  if (eq == std::string::npos) return false;
  key = Trim(trimmed.substr(0, eq));
  return !key.empty();
}

}  // namespace

std::string ApplyIniSettings(const std::string& text, const std::vector<IniSetting>& settings) {
  std::map<std::string, std::map<std::string, std::string>> wanted;  // section → key → value
  std::vector<std::string> section_order;                            // of sections to add
  for (const IniSetting& s : settings) {
    if (!wanted.count(s.section)) section_order.push_back(s.section);
    wanted[s.section][s.key] = s.value;
  }
  std::vector<Line> lines = SplitLines(text);
  std::map<std::string, std::set<std::string>> found;
  // Where a missing key goes: after the last key line of the section's last occurrence (or
  // after its header when it has no key).
  std::map<std::string, std::size_t> insert_after;
  std::string section;
  bool in_section = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string trimmed = Trim(lines[i].text);
    std::string name, key;
    if (SectionOf(trimmed, name)) {
      section = name;
      in_section = true;
      insert_after[section] = i;
      continue;
    }
    if (!in_section || !KeyOf(trimmed, key)) continue;
    insert_after[section] = i;
    const auto sec = wanted.find(section);
    if (sec == wanted.end()) continue;
    const auto it = sec->second.find(key);
    if (it == sec->second.end()) continue;
    found[section].insert(key);
    // Keep the indentation and the key as written; a '\r' line end stays.
    const std::string& raw = lines[i].text;
    const std::string indent = raw.substr(0, raw.find_first_not_of(" \t"));
    const bool cr = !raw.empty() && raw.back() == '\r';
    lines[i].text = indent + key + " = " + it->second + (cr ? "\r" : "");
  }
  // Missing keys, in the order given, inserted from the bottom up so indices stay valid;
  // those of missing sections go into new sections at the end.
  std::map<std::size_t, std::vector<std::string>, std::greater<>> inserts;
  std::map<std::string, std::vector<std::string>> new_sections;
  for (const IniSetting& s : settings) {
    if (found[s.section].count(s.key)) continue;
    found[s.section].insert(s.key);  // a key given twice is written once, with its last value
    const std::string line = s.key + " = " + wanted[s.section][s.key];
    const auto at = insert_after.find(s.section);
    if (at != insert_after.end()) {
      inserts[at->second].push_back(line);
    } else {
      new_sections[s.section].push_back(line);
    }
  }
  for (const auto& [after, new_lines] : inserts) {
    std::vector<Line> add;
    for (const std::string& l : new_lines) add.push_back({l, true});
    lines[after].newline = true;
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(after) + 1, add.begin(), add.end());
  }
  std::string appended;
  for (const std::string& sec : section_order) {
    if (insert_after.count(sec)) continue;
    appended += "\n[" + sec + "]\n";
    for (const std::string& l : new_sections[sec]) appended += l + "\n";
  }
  std::string out;
  for (const Line& l : lines) out += l.text + (l.newline ? "\n" : "");
  if (!appended.empty() && !out.empty() && out.back() != '\n') out += '\n';
  return out + (out.empty() && !appended.empty() ? appended.substr(1) : appended);
}

std::string IniCommentBlock(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) {
    // A line break inside a line would end the comment: each part is its own comment line.
    std::size_t start = 0;
    do {
      const std::size_t end = l.find('\n', start);
      out += "# " + l.substr(start, end == std::string::npos ? end : end - start) + "\n";
      start = end == std::string::npos ? l.size() + 1 : end + 1;
    } while (start <= l.size());
  }
  return out;
}

}  // namespace fp
