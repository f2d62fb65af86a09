// JsonWriter: a small, allocation-light JSON text builder for the dashboard's
// HTTP responses (output only; the server never parses JSON).
//
// Numbers that are not finite (NaN, inf) are written as null, so a missing
// alignment result or an empty series never produces invalid JSON. Strings are
// escaped per RFC 8259 (quotes, backslash, control characters); bytes >= 0x80
// pass through unchanged (the log's text is UTF-8).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::dashboard {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  // The next value (or Begin*) is this member of the enclosing object.
  JsonWriter& Key(std::string_view key);

  JsonWriter& String(std::string_view value);
  JsonWriter& Int(int64_t value);
  // Shortest round-trip representation.
  JsonWriter& Double(double value);
  // At most `decimals` digits after the point, trailing zeros dropped
  // (0.1 mm for metres at decimals = 4): keeps large arrays compact.
  JsonWriter& Fixed(double value, int decimals);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();
  // Inserts `json`, already valid JSON text, as one value.
  JsonWriter& Raw(std::string_view json);

  const std::string& str() const { return out_; }
  std::string Take() { return std::move(out_); }

 private:
  void BeforeValue();

  std::string out_;
  // One entry per open object/array: true until its first element is written.
  std::vector<bool> first_;
  bool after_key_ = false;
};

// `text` escaped as the body of a JSON string (no surrounding quotes).
std::string JsonEscape(std::string_view text);

}  // namespace swarm::dashboard
