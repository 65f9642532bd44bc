// The content lines of the project's text formats (.fp, .map, .desc, .truth, photo lists):
// blank lines and lines whose first non-blank character is '#' are skipped, and the number of
// the line returned is kept for "FILE:LINE: reason" errors. Not mrpt::io::CTextFileLinesParser:
// that one trims the lines it returns, also skips "%" and "//" lines, and ends silently when the
// stream fails, where these formats want the line as written and a read error reported.
#pragma once
#include <cstddef>
#include <istream>
#include <string>

namespace fp {

class ContentLineReader {
 public:
  /// `name` names the stream in errors (usually its file).
  ContentLineReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
  /// The next content line into `line`; false at the end of the stream. Throws fp::Error
  /// "NAME: read error after line N" when the stream fails other than by ending, and
  /// "NAME:LINE: a NUL byte ..." for a line that holds one (no text format does).
  bool Next(std::string& line);
  /// 1-based number of the line Next returned last (0 before the first).
  std::size_t number() const { return number_; }

 private:
  std::istream& in_;
  std::string name_;
  std::size_t number_ = 0;
};

}  // namespace fp
