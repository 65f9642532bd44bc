// printf into a string as long as the text needs. A fixed buffer cuts what does not fit, and a
// number printed with %f has as many digits as it is large (1e300 takes 301): a file line cut
// that way merges with the next or fails to read back.
#pragma once

#include <string>

namespace fp {

/// The text std::printf would print for `format` and the arguments, whole.
std::string Printf(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace fp
