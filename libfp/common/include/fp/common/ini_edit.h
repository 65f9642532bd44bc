// Editing an INI text in place: the values of some keys replaced, every other line (comments,
// blank lines, other keys, their order) kept byte for byte, so that a config a tool rewrites
// (fp-calibrate's fitted keys) still reads as the user wrote it. MRPT's CConfigFileMemory
// cannot do this: it drops every comment when it writes the file back.
#pragma once

#include <string>
#include <vector>

namespace fp {

/// One key to set: `value` under [section] `key`.
struct IniSetting {
  std::string section;
  std::string key;
  std::string value;
};

/// `text` with each setting applied. A key line "key = old" of the setting's section (every
/// occurrence of the section, which MRPT merges) becomes "key = value", its indentation kept;
/// a key the section lacks is added after the section's last key line (of its last
/// occurrence); a section the text lacks is appended, with its keys, at the end. Sections and
/// keys are matched exactly (as config.h's key check does). Lines are split at '\n'; a '\r'
/// before it is kept.
std::string ApplyIniSettings(const std::string& text, const std::vector<IniSetting>& settings);

/// `lines` as INI comment lines ("# line\n" each), e.g. a header naming what wrote the file.
std::string IniCommentBlock(const std::vector<std::string>& lines);

}  // namespace fp
