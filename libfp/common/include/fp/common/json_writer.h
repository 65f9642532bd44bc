// A minimal streaming JSON writer for the tools' reports. Hand-written because the reports
// are small and flat and the design card's dependencies carry no JSON library; it escapes
// strings, writes numbers in the shortest exact form and non-finite numbers as null.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fp {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  /// The key of the next value inside an object.
  JsonWriter& Key(std::string_view key);
  JsonWriter& String(std::string_view value);
  JsonWriter& Number(double value);
  JsonWriter& Integer(long long value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();

  /// The document so far, with a trailing newline once the outermost value is closed.
  const std::string& str() const { return out_; }

 private:
  void BeforeValue();
  void Indent();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace fp
