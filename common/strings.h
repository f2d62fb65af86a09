// Small string helpers shared across folders.
#pragma once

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

}  // namespace swarm::common
