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

}  // namespace swarm::common
