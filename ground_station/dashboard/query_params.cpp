#include "ground_station/dashboard/query_params.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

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

double QueryReader::Double(const std::string& name, double fallback, double min, double max) {
  const std::string* text = Find(name);
  if (text == nullptr) return fallback;
  double value = 0.0;
  const char* end = text->data() + text->size();
  const auto r = std::from_chars(text->data(), end, value);
  if (text->empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(value)) {
    Fail("query parameter '" + name + "' must be a number, got '" + *text + "'");
    return fallback;
  }
  if (value < min || value > max) {
    Fail("query parameter '" + name + "' must be in [" + std::to_string(min) + ", " + std::to_string(max) +
         "], got " + *text);
    return fallback;
  }
  return value;
}

int64_t QueryReader::Int(const std::string& name, int64_t fallback, int64_t min, int64_t max) {
  const std::string* text = Find(name);
  if (text == nullptr) return fallback;
  int64_t value = 0;
  const char* end = text->data() + text->size();
  const auto r = std::from_chars(text->data(), end, value);
  if (text->empty() || r.ec != std::errc() || r.ptr != end) {
    Fail("query parameter '" + name + "' must be an integer, got '" + *text + "'");
    return fallback;
  }
  if (value < min || value > max) {
    Fail("query parameter '" + name + "' must be in [" + std::to_string(min) + ", " + std::to_string(max) +
         "], got " + *text);
    return fallback;
  }
  return value;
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
