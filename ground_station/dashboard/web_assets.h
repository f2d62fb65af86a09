// The dashboard page's files (ground_station/web/ and Chart.js), embedded in
// the binary at build time by embed_assets.cmake. The server serves exactly
// these URL paths and nothing else.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

namespace swarm::dashboard {

struct WebAsset {
  const char* url_path;   // e.g. "/app.js"
  const char* mime_type;  // e.g. "text/javascript; charset=utf-8"
  const unsigned char* data;
  size_t size;
};

// The asset served at `url_path` (exact match), or nullptr.
const WebAsset* FindWebAsset(std::string_view url_path);
std::span<const WebAsset> AllWebAssets();

}  // namespace swarm::dashboard
