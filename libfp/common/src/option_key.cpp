#include "fp/common/option_key.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "fp/common/ini_value.h"

namespace fp {
namespace {

// std::from_chars takes no '+' sign, which atof and atoi (MRPT's read_double and read_int) take
// and people write ("direction = +1"): a '+' before a digit or a '.' is skipped.
std::string_view WithoutPlus(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' &&
      (std::isdigit(static_cast<unsigned char>(text[1])) || text[1] == '.')) {
    text.remove_prefix(1);
  }
  return text;
}

// The whole of `text` as a T, or the reason why not.
template <class T>
std::errc FromChars(std::string_view text, T& value) {
  text = WithoutPlus(text);
  const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
  if (r.ec == std::errc() && r.ptr != text.data() + text.size()) return std::errc::invalid_argument;
  return r.ec;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// "use a, b or c".
std::string UseNames(const std::vector<std::string>& names) {
  std::string out = "use ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

bool IsName(const OptionKey& key, const std::string& name) {
  return std::find(key.names.begin(), key.names.end(), name) != key.names.end();
}

}  // namespace

bool OptionRange::Contains(double value) const {
  const bool above_low = low_open ? value > low : value >= low;
  const bool below_high = high_open ? value < high : value <= high;
  return above_low && below_high;
}

std::string OptionRange::Describe() const {
  const bool has_low = std::isfinite(low), has_high = std::isfinite(high);
  if (has_low && has_high) {
    return std::string("in ") + (low_open ? "(" : "[") + ExactDoubleText(low) + ", " +
           ExactDoubleText(high) + (high_open ? ")" : "]");
  }
  if (has_low) return (low_open ? "> " : ">= ") + ExactDoubleText(low);
  if (has_high) return (high_open ? "< " : "<= ") + ExactDoubleText(high);
  return "";
}

OptionRange Above(double low) {
  return Interval('(', low, std::numeric_limits<double>::infinity(), ')');
}

OptionRange AtLeast(double low) {
  return Interval('[', low, std::numeric_limits<double>::infinity(), ')');
}

OptionRange Below(double high) {
  return Interval('(', -std::numeric_limits<double>::infinity(), high, ')');
}

OptionRange AtMost(double high) {
  return Interval('(', -std::numeric_limits<double>::infinity(), high, ']');
}

OptionRange Interval(char open, double low, double high, char close) {
  if ((open != '[' && open != '(') || (close != ']' && close != ')')) {
    throw std::invalid_argument("Interval: brackets must be '[' or '(' and ']' or ')'");
  }
  return {low, high, open == '(', close == ')'};
}

Error OptionError(const std::string& section, const std::string& key, const std::string& value,
                  const std::string& reason) {
  return Error("[" + section + "] " + key + "=" + value + ": " + reason);
}

OptionValue ParseOptionValue(const OptionKey& key, const std::string& section,
                             const std::string& text) {
  const auto fail = [&](const std::string& reason) {
    return OptionError(section, key.name, text, reason);
  };
  switch (key.kind) {
    case OptionKind::kReal: {
      double v = 0.0;
      const std::errc ec = FromChars(text, v);
      if (ec == std::errc::result_out_of_range) throw fail("out of the range of a double");
      if (ec != std::errc()) throw fail("not a number");
      if (!std::isfinite(v)) throw fail("not a finite number");
      return v;
    }
    case OptionKind::kInteger: {
      int v = 0;
      const std::errc ec = FromChars(text, v);
      if (ec == std::errc::result_out_of_range) {
        throw fail("out of the integer range [" + std::to_string(std::numeric_limits<int>::min()) +
                   ", " + std::to_string(std::numeric_limits<int>::max()) + "]");
      }
      if (ec != std::errc()) throw fail("not an integer");
      return v;
    }
    case OptionKind::kBool: {
      const std::string s = Lower(text);
      if (s == "true" || s == "yes" || s == "1") return true;
      if (s == "false" || s == "no" || s == "0") return false;
      throw fail("not a boolean (use true, false, yes, no, 1 or 0)");
    }
    case OptionKind::kEnumeration:
      if (!IsName(key, text)) throw fail(UseNames(key.names));
      return text;
    case OptionKind::kString:
      break;
  }
  return text;
}

std::string FormatOptionValue(const OptionKey& key, const OptionValue& value) {
  switch (key.kind) {
    case OptionKind::kReal:
      return ExactDoubleText(std::get<double>(value));
    case OptionKind::kInteger:
      return std::to_string(std::get<int>(value));
    case OptionKind::kBool:
      return std::get<bool>(value) ? "true" : "false";
    case OptionKind::kString:
    case OptionKind::kEnumeration:
      break;
  }
  return std::get<std::string>(value);
}

void CheckOptionValue(const OptionKey& key, const std::string& section, const OptionValue& value) {
  const auto fail = [&](const std::string& reason) {
    return OptionError(section, key.name, FormatOptionValue(key, value), reason);
  };
  double number = 0.0;
  switch (key.kind) {
    case OptionKind::kReal:
      number = std::get<double>(value);
      if (!std::isfinite(number)) throw fail("must be finite");
      // A subnormal (4.9e-324) is no setting anyone means, and dividing by it overflows.
      if (number != 0.0 && std::fpclassify(number) == FP_SUBNORMAL) {
        throw fail("must be 0 or a normal number (not subnormal)");
      }
      break;
    case OptionKind::kInteger:
      number = std::get<int>(value);
      break;
    case OptionKind::kEnumeration:
      if (!IsName(key, std::get<std::string>(value))) throw fail(UseNames(key.names));
      return;
    case OptionKind::kBool:
    case OptionKind::kString:
      return;
  }
  if (!key.range.Contains(number)) {
    throw fail("must be " + key.range.Describe() + (key.note.empty() ? "" : " (" + key.note + ")"));
  }
}

}  // namespace fp
