// One key of an options struct's INI section (option_table.h lists them): its name, the kind of
// its value and the values it may take; and the text of a value, strictly: what a file may say
// (ParseOptionValue), what a saved file says (FormatOptionValue, exact for reals) and whether a
// value is valid (CheckOptionValue). Every error is one fp::Error "[section] key=value: reason".
#pragma once

#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "fp/common/error.h"

namespace fp {

/// The values a real or an integer key may take: an interval whose ends are open or closed; an
/// infinite end is no bound.
struct OptionRange {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = false;
  bool high_open = false;

  bool Contains(double value) const;
  /// As an error message says it: "> 0", ">= 0", "< 90", "<= 1", "in [0, 1)"; "" if unbounded.
  std::string Describe() const;
};

OptionRange Above(double low);    ///< > low
OptionRange AtLeast(double low);  ///< >= low
OptionRange Below(double high);   ///< < high
OptionRange AtMost(double high);  ///< <= high
/// An interval written as in mathematics: Interval('[', 0, 1, ')') is [0, 1). Throws
/// std::invalid_argument for brackets other than '[', '(' and ']', ')'.
OptionRange Interval(char open, double low, double high, char close);

enum class OptionKind { kReal, kInteger, kBool, kString, kEnumeration };

/// A key's value: double (real), int (integer), bool, or std::string (string; enumeration: its
/// name).
using OptionValue = std::variant<double, int, bool, std::string>;

struct OptionKey {
  std::string name;
  OptionKind kind = OptionKind::kReal;
  /// Real and integer keys. A real must also be finite.
  OptionRange range;
  /// Enumeration keys: the names the value may take.
  std::vector<std::string> names;
  /// Said after a range error, in parentheses, e.g. "0 = no limit".
  std::string note;
};

/// The value `text` stands for (the text as read_string gives it: trimmed, without a "//"
/// comment). Strict, unlike MRPT's read_double, read_int and read_bool, which read "abc" as 0,
/// "2kelvin" as 2 and "maybe" as false: a real is the whole text a finite double (std::from_chars;
/// "1e999", "inf" and "nan" are errors), an integer the whole text an int, a bool one of true,
/// false, yes, no (any case), 1 or 0 (what read_bool names, and its 1 and 0), an enumeration one
/// of its names. A leading '+' is allowed on numbers, as atof and atoi allow it. Throws fp::Error
/// "[section] key=text: reason".
OptionValue ParseOptionValue(const OptionKey& key, const std::string& section,
                             const std::string& text);

/// The text a saved file holds: a real exact (the shortest text that reads back to the same
/// double), an integer in decimal, a bool "true" or "false", a string or a name as it is.
std::string FormatOptionValue(const OptionKey& key, const OptionValue& value);

/// Throws fp::Error "[section] key=value: must be ..." when a real is not finite or subnormal, a
/// number is out of the key's range, or an enumeration's value is none of its names.
void CheckOptionValue(const OptionKey& key, const std::string& section, const OptionValue& value);

/// "[section] key=value: reason".
Error OptionError(const std::string& section, const std::string& key, const std::string& value,
                  const std::string& reason);

}  // namespace fp
