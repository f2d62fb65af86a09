#include "ground_station/dashboard/query_params.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <type_traits>

namespace swarm::dashboard {

QueryReader::QueryReader(const QueryMap& params, const std::vector<std::string>& allowed) : params_(params) {
  for (auto it = params_.begin(); it != params_.end(); it = params_.upper_bound(it->first)) {
    if (std::find(allowed.begin(), allowed.end(), it->first) == allowed.end()) {
      Fail("unknown query parameter '" + it->first + "'");
      return;
    }
    if (params_.count(it->first) > 1) {
      Fail("query parameter '" + it->first + "' given more than once");
      return;
    }
  }
}

void QueryReader::Fail(const std::string& message) {
  if (error_.empty()) error_ = message;
}

const std::string* QueryReader::Find(const std::string& name) const {
  const auto it = params_.find(name);
  return it == params_.end() ? nullptr : &it->second;
}

namespace {

// `text` as a T in [min, max]; nullopt and `error` naming the parameter otherwise.
template <typename T>
std::optional<T> ParseInRange(const std::string& name, const std::string& text, T min, T max, const char* what,
                              std::string* error) {
  T value{};
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, value);
  bool ok = !text.empty() && r.ec == std::errc() && r.ptr == end;
  if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(value);
  if (!ok) {
    *error = "query parameter '" + name + "' must be " + what + ", got '" + text + "'";
    return std::nullopt;
  }
  if (value < min || value > max) {
    *error = "query parameter '" + name + "' must be in [" + std::to_string(min) + ", " + std::to_string(max) +
             "], got " + text;
    return std::nullopt;
  }
  return value;
}

}  // namespace

template <typename T>
T QueryReader::Number(const std::string& name, T fallback, T min, T max, const char* what) {
  const std::string* text = Find(name);
  if (text == nullptr) return fallback;
  std::string error;
  const std::optional<T> v = ParseInRange(name, *text, min, max, what, &error);
  if (!v) Fail(error);
  return v.value_or(fallback);
}

double QueryReader::Double(const std::string& name, double fallback, double min, double max) {
  return Number(name, fallback, min, max, "a number");
}

int64_t QueryReader::Int(const std::string& name, int64_t fallback, int64_t min, int64_t max) {
  return Number(name, fallback, min, max, "an integer");
}

std::string QueryReader::Id(const std::string& name, const std::string& fallback) {
  const std::string* text = Find(name);
  if (text == nullptr) return fallback;
  const bool good_chars = std::all_of(text->begin(), text->end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.' || c == ':';
  });
  if (text->empty() || text->size() > 64 || !good_chars) {
    Fail("query parameter '" + name + "' must be 1-64 characters of [A-Za-z0-9_.:-]");
    return fallback;
  }
  return *text;
}

}  // namespace swarm::dashboard
