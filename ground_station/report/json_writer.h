// JsonWriter: a tiny streaming JSON writer (objects, arrays, scalars) for the
// report's summary.json. Output is pretty-printed with two-space indents.
// Doubles are written in the shortest form that reads back exactly; NaN,
// infinities and empty optionals become null. Strings are escaped per RFC 8259.
// Misuse (a value without a key inside an object, unbalanced End) throws
// std::logic_error: it is a programming error, not bad input.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::report {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view key);

  JsonWriter& Null();
  JsonWriter& Bool(bool v);
  JsonWriter& Int(int64_t v);
  JsonWriter& Number(double v);  // non-finite: null
  JsonWriter& Number(const std::optional<double>& v);
  JsonWriter& String(std::string_view v);

  // Key + value shorthands.
  JsonWriter& Field(std::string_view key, double v) { return Key(key).Number(v); }
  JsonWriter& Field(std::string_view key, const std::optional<double>& v) { return Key(key).Number(v); }
  JsonWriter& Field(std::string_view key, std::string_view v) { return Key(key).String(v); }
  JsonWriter& Field(std::string_view key, const char* v) { return Key(key).String(v); }
  JsonWriter& IntField(std::string_view key, int64_t v) { return Key(key).Int(v); }
  JsonWriter& BoolField(std::string_view key, bool v) { return Key(key).Bool(v); }

  // The document; throws std::logic_error if containers are still open.
  const std::string& str() const;

 private:
  enum class Scope { kObject, kArray };
  void BeforeValue();
  void Newline();

  std::string out_;
  std::vector<Scope> stack_;
  std::vector<bool> first_;
  bool key_pending_ = false;
};

// `s` escaped and quoted as a JSON string.
std::string JsonQuote(std::string_view s);

}  // namespace swarm::report
