// Small string helpers shared across folders.
#pragma once

#include <string>
#include <vector>

namespace swarm::common {

// "a,b,c"; empty for no items (the log's comma-separated id lists).
inline std::string JoinWithCommas(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) {
    if (!out.empty()) out += ',';
    out += s;
  }
  return out;
}

}  // namespace swarm::common
