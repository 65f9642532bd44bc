// The table of an options struct's INI keys, declared once per struct (in its .cpp): for each
// key its name, where its value lives in the struct (a member, or a member of a member), its kind
// and its range (option_key.h). From the table alone the struct is loaded strictly, saved
// exactly (save → load gives identical options) and range-checked, with one message format:
//
//   const OptionTable<RawlogOptions>& RawlogOptions::Table() {
//     static const OptionTable<RawlogOptions> table{{
//         RealKey("frame_window_s", &RawlogOptions::frame_window_s, AtLeast(0)),
//     }};
//     return table;
//   }
//   void RawlogOptions::Validate() const { Table().Validate(*this); }
//
// An options struct derives from TableOptions<itself>, which gives it MRPT's loadFromConfigFile
// (the table's Load, then the struct's Validate()) and saveToConfigFile (the table's Save).
// Checks across keys that a range cannot express (low < high) follow the table's in Validate():
// RequireBelow, RequireAtMost or Reject, in the same message format.
#pragma once

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/config/CLoadableOptions.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fp/common/option_key.h"

namespace fp {

/// A key of the options struct O, with how to read and write its value in an O.
template <class O>
struct OptionField {
  OptionKey key;
  std::function<OptionValue(const O&)> get;
  std::function<void(O&, const OptionValue&)> set;
};

namespace option_detail {

/// A field whose value is `access(o)`, a T& (const T& for a const O).
template <class O, class T, class Access>
OptionField<O> Field(OptionKey key, Access access) {
  return {std::move(key),
          [access](const O& o) { return OptionValue(std::in_place_type<T>, access(o)); },
          [access](O& o, const OptionValue& v) { access(o) = std::get<T>(v); }};
}

template <class O, class T>
OptionField<O> Field(OptionKey key, T O::*member) {
  return Field<O, T>(
      std::move(key), [member](auto& o) -> auto& { return o.*member; });
}

}  // namespace option_detail

/// A real key at `member`; optionally a range and a note said after a range error.
template <class O>
OptionField<O> RealKey(std::string name, double O::*member, OptionRange range = {},
                       std::string note = {}) {
  return option_detail::Field(
      OptionKey{std::move(name), OptionKind::kReal, range, {}, std::move(note)}, member);
}

/// A real key at `(o.*part).*member`, e.g. UncertaintyModel's edge.low_bound.
template <class O, class Part>
OptionField<O> RealKey(std::string name, Part O::*part, double Part::*member,
                       OptionRange range = {}, std::string note = {}) {
  return option_detail::Field<O, double>(
      OptionKey{std::move(name), OptionKind::kReal, range, {}, std::move(note)},
      [ part, member ](auto& o) -> auto& { return (o.*part).*member; });
}

template <class O>
OptionField<O> IntegerKey(std::string name, int O::*member, OptionRange range = {},
                          std::string note = {}) {
  return option_detail::Field(
      OptionKey{std::move(name), OptionKind::kInteger, range, {}, std::move(note)}, member);
}

/// An integer key at `(o.*part).*member`, as the real one above.
template <class O, class Part>
OptionField<O> IntegerKey(std::string name, Part O::*part, int Part::*member,
                          OptionRange range = {}, std::string note = {}) {
  return option_detail::Field<O, int>(
      OptionKey{std::move(name), OptionKind::kInteger, range, {}, std::move(note)},
      [ part, member ](auto& o) -> auto& { return (o.*part).*member; });
}

template <class O>
OptionField<O> BoolKey(std::string name, bool O::*member) {
  return option_detail::Field(OptionKey{std::move(name), OptionKind::kBool, {}, {}, {}}, member);
}

/// A boolean key at `(o.*part).*member`, as the real one above.
template <class O, class Part>
OptionField<O> BoolKey(std::string name, Part O::*part, bool Part::*member) {
  return option_detail::Field<O, bool>(
      OptionKey{std::move(name), OptionKind::kBool, {}, {}, {}},
      [ part, member ](auto& o) -> auto& { return (o.*part).*member; });
}

template <class O>
OptionField<O> StringKey(std::string name, std::string O::*member) {
  return option_detail::Field(OptionKey{std::move(name), OptionKind::kString, {}, {}, {}}, member);
}

namespace option_detail {

/// An enumeration field whose value is `access(o)`, an E& (const E& for a const O).
template <class O, class E, class Access>
OptionField<O> EnumerationField(std::string name, Access access,
                                std::vector<std::pair<std::string, E>> values) {
  OptionKey key{std::move(name), OptionKind::kEnumeration, {}, {}, {}};
  for (const auto& nv : values) key.names.push_back(nv.first);
  const auto get = [access, values](const O& o) {
    for (const auto& [n, v] : values) {
      if (access(o) == v) return OptionValue(n);
    }
    // Not one of the names: its number, which CheckOptionValue reports.
    return OptionValue(std::to_string(static_cast<long long>(access(o))));
  };
  const auto set = [access, values](O& o, const OptionValue& value) {
    for (const auto& [n, v] : values) {
      if (n == std::get<std::string>(value)) access(o) = v;
    }
  };
  return {std::move(key), get, set};
}

}  // namespace option_detail

/// An enumeration key at `member`: the INI holds one of the names, each standing for its value.
template <class O, class E>
OptionField<O> EnumerationKey(std::string name, E O::*member,
                              std::vector<std::pair<std::string, E>> values) {
  return option_detail::EnumerationField<O, E>(
      std::move(name), [member](auto& o) -> auto& { return o.*member; }, std::move(values));
}

/// An enumeration key at `(o.*part).*member`, as the real one above.
template <class O, class Part, class E>
OptionField<O> EnumerationKey(std::string name, Part O::*part, E Part::*member,
                              std::vector<std::pair<std::string, E>> values) {
  return option_detail::EnumerationField<O, E>(
      std::move(name), [ part, member ](auto& o) -> auto& { return (o.*part).*member; },
      std::move(values));
}

/// The keys of the options struct O, whose section is O::kSection.
template <class O>
class OptionTable {
 public:
  explicit OptionTable(std::vector<OptionField<O>> fields)
      : section_(O::kSection), fields_(std::move(fields)) {}

  const std::string& section() const { return section_; }

  /// The keys' names, in the table's order (the order Save writes them in).
  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const auto& f : fields_) keys.push_back(f.key.name);
    return keys;
  }

  /// The key `name` (its kind, range, ...). Throws std::logic_error if the table has none.
  const OptionKey& Key(const std::string& name) const { return Find(name).key; }

  /// The text Save writes for `key` (exact, so equal texts are equal values).
  std::string Text(const O& o, const std::string& key) const {
    const OptionField<O>& f = Find(key);
    return FormatOptionValue(f.key, f.get(o));
  }

  /// Reads every key that `section` of `c` holds into `o`, strictly (ParseOptionValue); keys it
  /// does not hold keep their values in `o`. Throws fp::Error "[section] key=value: reason".
  void Load(const mrpt::config::CConfigFileBase& c, const std::string& section, O& o) const {
    for (const auto& f : fields_) {
      if (!c.keyExists(section, f.key.name)) continue;
      f.set(o, ParseOptionValue(f.key, section, c.read_string(section, f.key.name, "")));
    }
  }

  /// Writes every key, reals exactly.
  void Save(mrpt::config::CConfigFileBase& c, const std::string& section, const O& o) const {
    for (const auto& f : fields_) c.write(section, f.key.name, FormatOptionValue(f.key, f.get(o)));
  }

  /// Throws fp::Error "[section] key=value: must be ..." for the first key whose value is out of
  /// its range (or, for a real, not finite).
  void Validate(const O& o) const {
    for (const auto& f : fields_) CheckOptionValue(f.key, section_, f.get(o));
  }

  /// Throws fp::Error "[section] key=value: reason", for a check the ranges cannot express.
  [[noreturn]] void Reject(const O& o, const std::string& key, const std::string& reason) const {
    throw OptionError(section_, key, Text(o, key), reason);
  }

  /// Throws "[section] a=value: must be < b=value" unless the number a is below the number b.
  void RequireBelow(const O& o, const std::string& a, const std::string& b) const {
    if (!(Number(o, a) < Number(o, b))) Reject(o, a, "must be < " + b + "=" + Text(o, b));
  }

  /// Throws "[section] a=value: must be <= b=value" unless a <= b.
  void RequireAtMost(const O& o, const std::string& a, const std::string& b) const {
    if (!(Number(o, a) <= Number(o, b))) Reject(o, a, "must be <= " + b + "=" + Text(o, b));
  }

 private:
  const OptionField<O>& Find(const std::string& key) const {
    for (const auto& f : fields_) {
      if (f.key.name == key) return f;
    }
    throw std::logic_error("[" + section_ + "] has no key '" + key + "' in its option table");
  }

  double Number(const O& o, const std::string& key) const {
    const OptionValue v = Find(key).get(o);
    if (const int* i = std::get_if<int>(&v)) return *i;
    return std::get<double>(v);
  }

  std::string section_;
  std::vector<OptionField<O>> fields_;
};

/// The base of an options struct O that declares `static const OptionTable<O>& Table()` and
/// `void Validate() const`: loading reads the table's keys strictly, then validates; saving
/// writes them exactly.
template <class O>
class TableOptions : public mrpt::config::CLoadableOptions {
 public:
  /// Reads the section; missing keys keep their current values; then O::Validate().
  void loadFromConfigFile(const mrpt::config::CConfigFileBase& source,
                          const std::string& section) override {
    O& self = static_cast<O&>(*this);
    O::Table().Load(source, section, self);
    self.Validate();
  }

  void saveToConfigFile(mrpt::config::CConfigFileBase& target,
                        const std::string& section) const override {
    O::Table().Save(target, section, static_cast<const O&>(*this));
  }
};

}  // namespace fp
