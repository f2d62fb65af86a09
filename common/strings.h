// Small string helpers shared across folders.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm::common {

// "a,b,c"; empty for no items; an empty item keeps its place ("a,,c"): the
// log's comma-separated id lists and the sweep's CSV rows.
inline std::string JoinWithCommas(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i != 0) out += ',';
    out += items[i];
  }
  return out;
}

// `text` cut at every `separator`: "a.b" -> {"a", "b"}, "" -> {""}, "a," ->
// {"a", ""} (as many items as separators plus one).
inline std::vector<std::string> SplitAt(const std::string& text, char separator) {
  std::vector<std::string> items;
  std::string item;
  for (char c : text) {
    if (c == separator) {
      items.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  items.push_back(item);
  return items;
}

// The number `text` spells, all of it ("1.5", "2e3"; std::stod's syntax);
// std::nullopt for "", "1.5x", "abc" or a value out of double's range. The
// callers check their own ranges and name the option or line in the error.
inline std::optional<double> ParseWholeDouble(const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::logic_error&) {  // invalid_argument, out_of_range
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return v;
}

}  // namespace swarm::common
