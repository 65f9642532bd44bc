// An error message as one printable line. Messages quote what they read (a field, a line), and
// MRPT's exceptions carry a location and a call-stack backtrace over many lines; a message from
// a binary file would print its bytes to the terminal. The tools print every error through this.
#pragma once

#include <string>
#include <string_view>

namespace fp {

/// `text` on one line: MRPT's "==== MRPT exception ====" banner, its "Message:" label and
/// everything from its "Location:" or backtrace on are dropped; line breaks and tabs become
/// blanks; other control bytes, DEL and bytes that are not valid UTF-8 become "\xNN". A word
/// (a run without blanks: a path, an echoed value) longer than a third of `max_chars` keeps its
/// start and end around "..."; a line still longer than `max_chars` keeps its first third and
/// the rest of its end around " ... ", so that the problem, said after what it quotes, stays.
std::string OneLineMessage(std::string_view text, std::size_t max_chars = 600);

}  // namespace fp
