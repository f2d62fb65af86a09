#include "common/json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace swarm::json {

std::string JsonEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += ch;  // UTF-8 bytes pass through
        }
    }
  }
  return out;
}

std::string JsonQuote(std::string_view text) { return '"' + JsonEscape(text) + '"'; }

std::string JsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void JsonWriter::Newline() {
  if (layout_ != Layout::kIndented) return;
  out_ += '\n';
  out_.append(2 * stack_.size(), ' ');
}

void JsonWriter::Separator() {
  if (!first_.back()) out_ += ',';
  first_.back() = false;
  Newline();
}

void JsonWriter::BeforeValue() {
  if (stack_.empty()) {
    if (!out_.empty()) throw std::logic_error("JsonWriter: a second top-level value");
    return;
  }
  if (stack_.back() == Scope::kObject) {
    if (!key_pending_) throw std::logic_error("JsonWriter: value in an object without a key");
    key_pending_ = false;
    return;
  }
  Separator();
}

JsonWriter& JsonWriter::Key(std::string_view key) {
  if (stack_.empty() || stack_.back() != Scope::kObject || key_pending_) {
    throw std::logic_error("JsonWriter: key outside an object");
  }
  Separator();
  out_ += '"';
  out_ += JsonEscape(key);
  out_ += layout_ == Layout::kIndented ? "\": " : "\":";
  key_pending_ = true;
  return *this;
}

JsonWriter& JsonWriter::Open(Scope scope, char bracket) {
  BeforeValue();
  out_ += bracket;
  stack_.push_back(scope);
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::BeginObject() { return Open(Scope::kObject, '{'); }
JsonWriter& JsonWriter::BeginArray() { return Open(Scope::kArray, '['); }

JsonWriter& JsonWriter::Close(Scope scope, char bracket) {
  if (stack_.empty() || stack_.back() != scope || key_pending_) {
    throw std::logic_error(scope == Scope::kObject ? "JsonWriter: EndObject without an open object"
                                                   : "JsonWriter: EndArray without an open array");
  }
  const bool empty = first_.back();
  stack_.pop_back();
  first_.pop_back();
  if (!empty) Newline();
  out_ += bracket;
  if (stack_.empty() && layout_ == Layout::kIndented) out_ += '\n';
  return *this;
}

JsonWriter& JsonWriter::EndObject() { return Close(Scope::kObject, '}'); }
JsonWriter& JsonWriter::EndArray() { return Close(Scope::kArray, ']'); }

JsonWriter& JsonWriter::Null() {
  BeforeValue();
  out_ += "null";
  return *this;
}

JsonWriter& JsonWriter::Bool(bool v) {
  BeforeValue();
  out_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::Int(int64_t v) {
  BeforeValue();
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out_.append(buf, res.ptr);
  return *this;
}

JsonWriter& JsonWriter::Number(double v) {
  BeforeValue();
  out_ += JsonNumber(v);
  return *this;
}

JsonWriter& JsonWriter::Number(const std::optional<double>& v) { return v ? Number(*v) : Null(); }

JsonWriter& JsonWriter::Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return Null();
  BeforeValue();
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string_view text(buf, static_cast<size_t>(res.ptr - buf));
  if (text.find('.') != std::string_view::npos) {
    while (text.back() == '0') text.remove_suffix(1);
    if (text.back() == '.') text.remove_suffix(1);
  }
  if (text == "-0") text = "0";
  out_ += text;
  return *this;
}

JsonWriter& JsonWriter::String(std::string_view v) {
  BeforeValue();
  out_ += '"';
  out_ += JsonEscape(v);
  out_ += '"';
  return *this;
}

JsonWriter& JsonWriter::Raw(std::string_view json) {
  BeforeValue();
  out_ += json;
  return *this;
}

const std::string& JsonWriter::str() const {
  if (!stack_.empty()) throw std::logic_error("JsonWriter: unclosed object or array");
  return out_;
}

std::string JsonWriter::Take() {
  if (!stack_.empty()) throw std::logic_error("JsonWriter: unclosed object or array");
  return std::move(out_);
}

}  // namespace swarm::json
