// Numbers in the project's text formats (.fp, .map, truth, CARMEN, photo lists), read strictly:
// the whole text must be the number (std::from_chars: no blanks, no unit, no "0x"), a real must
// be finite and an integer must fit its type, so that "4294967296" is never read as 0 nor
// "1e300" cast to an int (undefined behaviour).
#pragma once

#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace fp {

enum class NumberStatus { kOk, kNotANumber, kOutOfRange };

/// Reads all of `text` into `value` (an integer type or double). kOutOfRange when the number does
/// not fit `value`'s type (or, for a double, is not finite); `value` is then unchanged.
template <class T>
NumberStatus ParseStrictNumber(std::string_view text, T& value) {
  static_assert(std::is_arithmetic_v<T>, "a number type");
  T v{};
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ptr != text.data() + text.size()) {
    return r.ec == std::errc::result_out_of_range && r.ptr == text.data() + text.size()
               ? NumberStatus::kOutOfRange
               : NumberStatus::kNotANumber;
  }
  if (r.ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (r.ec != std::errc()) return NumberStatus::kNotANumber;
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) return NumberStatus::kOutOfRange;
  }
  value = v;
  return NumberStatus::kOk;
}

}  // namespace fp
