// Test-only: a small strict JSON reader, so tests can check the documents the
// project writes (dashboard endpoints, the report's summary.json) by structure
// and that they are valid JSON (the code itself only writes JSON). Throws
// std::runtime_error naming the offset on a syntax error.
#pragma once

#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm::common::testing {

struct Json {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject } type = Type::kNull;
  bool b = false;
  double num = 0.0;
  std::string str;
  std::vector<Json> arr;
  std::map<std::string, Json> obj;

  const Json& operator[](const std::string& key) const {
    static const Json kNull;
    auto it = obj.find(key);
    return it == obj.end() ? kNull : it->second;
  }
  const Json& operator[](size_t i) const { return arr.at(i); }
  // The value at a dotted path of object keys, "robots.epuck1.scale"; throws
  // naming the path when a key is missing.
  const Json& At(const std::string& dotted_path) const {
    const Json* v = this;
    size_t from = 0;
    for (;;) {
      const size_t dot = dotted_path.find('.', from);
      const auto it = v->obj.find(dotted_path.substr(from, dot - from));
      if (it == v->obj.end()) throw std::runtime_error("no '" + dotted_path + "' in the document");
      v = &it->second;
      if (dot == std::string::npos) return *v;
      from = dot + 1;
    }
  }
  bool HasPath(const std::string& dotted_path) const {
    try {
      At(dotted_path);
      return true;
    } catch (const std::runtime_error&) {
      return false;
    }
  }
  bool is_null() const { return type == Type::kNull; }
  bool has(const std::string& key) const { return obj.count(key) != 0; }
  size_t size() const { return type == Type::kArray ? arr.size() : obj.size(); }
};

class JsonParser {
 public:
  static Json Parse(const std::string& text) {
    JsonParser p(text);
    Json v = p.Value();
    p.Skip();
    if (p.pos_ != text.size()) throw std::runtime_error("trailing text at " + std::to_string(p.pos_));
    return v;
  }

 private:
  explicit JsonParser(const std::string& s) : s_(s) {}
  void Skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  char Peek() {
    Skip();
    if (pos_ >= s_.size()) throw std::runtime_error("unexpected end");
    return s_[pos_];
  }
  void Expect(char c) {
    if (Peek() != c) throw std::runtime_error(std::string("expected ") + c + " at " + std::to_string(pos_));
    ++pos_;
  }
  std::string String() {
    Expect('"');
    std::string out;
    while (pos_ < s_.size() && s_[pos_] != '"') {
      if (s_[pos_] == '\\') {
        ++pos_;
        const char e = s_.at(pos_);
        if (e == 'n') out += '\n';
        else if (e == 't') out += '\t';
        else if (e == 'r') out += '\r';
        else if (e == 'u') { out += static_cast<char>(std::strtol(s_.substr(pos_ + 1, 4).c_str(), nullptr, 16)); pos_ += 4; }
        else out += e;
        ++pos_;
      } else if (static_cast<unsigned char>(s_[pos_]) < 0x20) {
        throw std::runtime_error("control character in a string at " + std::to_string(pos_));
      } else {
        out += s_[pos_++];
      }
    }
    Expect('"');
    return out;
  }
  Json Value() {
    Json v;
    const char c = Peek();
    if (c == '{') {
      v.type = Json::Type::kObject;
      ++pos_;
      if (Peek() == '}') { ++pos_; return v; }
      while (true) {
        std::string key = String();
        Expect(':');
        v.obj[key] = Value();
        if (Peek() == ',') { ++pos_; continue; }
        Expect('}');
        return v;
      }
    }
    if (c == '[') {
      v.type = Json::Type::kArray;
      ++pos_;
      if (Peek() == ']') { ++pos_; return v; }
      while (true) {
        v.arr.push_back(Value());
        if (Peek() == ',') { ++pos_; continue; }
        Expect(']');
        return v;
      }
    }
    if (c == '"') {
      v.type = Json::Type::kString;
      v.str = String();
      return v;
    }
    if (s_.compare(pos_, 4, "null") == 0) { pos_ += 4; return v; }
    if (s_.compare(pos_, 4, "true") == 0) { pos_ += 4; v.type = Json::Type::kBool; v.b = true; return v; }
    if (s_.compare(pos_, 5, "false") == 0) { pos_ += 5; v.type = Json::Type::kBool; return v; }
    char* end = nullptr;
    v.num = std::strtod(s_.c_str() + pos_, &end);
    if (end == s_.c_str() + pos_) throw std::runtime_error("bad value at " + std::to_string(pos_));
    v.type = Json::Type::kNumber;
    pos_ = static_cast<size_t>(end - s_.c_str());
    return v;
  }

  const std::string& s_;
  size_t pos_ = 0;
};

}  // namespace swarm::common::testing
