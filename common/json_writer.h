// JsonWriter: the one small streaming JSON text builder (output only) used by
// the report's summary.json, the dashboard's HTTP responses and the spec's
// params_json. Two layouts: compact (no whitespace: HTTP bodies, log columns)
// and indented (two-space indents, "key": value, a final newline: files people
// read).
//
// Numbers: shortest text that reads back to the same double; NaN, infinities
// and empty optionals become null, so a missing result never produces invalid
// JSON. Strings are escaped per RFC 8259 (quote, backslash, control
// characters); bytes >= 0x80 pass through unchanged (text is UTF-8).
// Misuse (a value without a key inside an object, a key outside one, an
// unbalanced End, reading an unfinished document) throws std::logic_error: it
// is a programming error, not bad input.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::json {

class JsonWriter {
 public:
  enum class Layout { kCompact, kIndented };

  explicit JsonWriter(Layout layout = Layout::kCompact) : layout_(layout) {}

  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  // The next value (or Begin*) is this member of the enclosing object.
  JsonWriter& Key(std::string_view key);

  JsonWriter& Null();
  JsonWriter& Bool(bool v);
  JsonWriter& Int(int64_t v);
  JsonWriter& Number(double v);  // shortest round-trip; non-finite: null
  JsonWriter& Number(const std::optional<double>& v);  // empty: null
  // At most `decimals` digits after the point, trailing zeros and a "-0" sign
  // dropped (0.1 mm for metres at decimals = 4): keeps large arrays compact.
  JsonWriter& Fixed(double v, int decimals);
  JsonWriter& String(std::string_view v);
  // Inserts `json`, already valid JSON text, as one value.
  JsonWriter& Raw(std::string_view json);

  // Key + value shorthands.
  JsonWriter& Field(std::string_view key, double v) { return Key(key).Number(v); }
  JsonWriter& Field(std::string_view key, const std::optional<double>& v) { return Key(key).Number(v); }
  JsonWriter& Field(std::string_view key, std::string_view v) { return Key(key).String(v); }
  JsonWriter& Field(std::string_view key, const char* v) { return Key(key).String(v); }
  JsonWriter& IntField(std::string_view key, int64_t v) { return Key(key).Int(v); }
  JsonWriter& BoolField(std::string_view key, bool v) { return Key(key).Bool(v); }

  // The document; throw std::logic_error if containers are still open.
  const std::string& str() const;
  std::string Take();

 private:
  enum class Scope { kObject, kArray };
  void BeforeValue();
  void Separator();  // ',' between elements, then the indented-layout newline
  void Newline();
  JsonWriter& Open(Scope scope, char bracket);   // Begin*: the bracket, a new scope
  JsonWriter& Close(Scope scope, char bracket);  // End*: checks the scope, the bracket

  Layout layout_;
  std::string out_;
  std::vector<Scope> stack_;
  // One entry per open container: true until its first element is written.
  std::vector<bool> first_;
  bool key_pending_ = false;
};

// `text` escaped as the body of a JSON string (no surrounding quotes).
std::string JsonEscape(std::string_view text);
// `text` escaped and quoted as a JSON string.
std::string JsonQuote(std::string_view text);
// `v` as a JSON number with round-trip precision; non-finite: "null".
std::string JsonNumber(double v);

}  // namespace swarm::json
