#include "tools/vlab/link_model.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/strings.h"

namespace swarm::vlab {
namespace {

bool IsBroadcast(const uint8_t* d) {
  return std::all_of(d, d + 6, [](uint8_t b) { return b == 0xff; });
}
bool IsIpMulticast(const uint8_t* d) {
  return (d[0] == 0x01 && d[1] == 0x00 && d[2] == 0x5e) || (d[0] == 0x33 && d[1] == 0x33);
}

double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

void Validate(const LinkParams& p) {
  if (!(p.loss >= 0.0 && p.loss <= 1.0)) throw std::invalid_argument("loss = " + std::to_string(p.loss) + ": must be in [0, 1]");
  if (p.delay_ns < 0) throw std::invalid_argument("delay_ms must be >= 0");
  if (p.jitter_ns < 0) throw std::invalid_argument("jitter_ms must be >= 0");
}

void ParseLinkParams(const std::string& text, LinkParams& p) {
  std::istringstream in(text);
  std::string token;
  LinkParams out = p;
  while (in >> token) {
    const size_t eq = token.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("'" + token + "': expected key=value");
    const std::string key = token.substr(0, eq);
    const std::string value = token.substr(eq + 1);
    const std::optional<double> parsed = common::ParseWholeDouble(value);
    if (!parsed) throw std::invalid_argument("'" + token + "': not a number");
    const double v = *parsed;
    if (key == "loss") {
      out.loss = v;
    } else if (key == "delay_ms") {
      out.delay_ns = static_cast<int64_t>(v * 1e6);
    } else if (key == "jitter_ms") {
      out.jitter_ns = static_cast<int64_t>(v * 1e6);
    } else if (key == "up") {
      out.up = v != 0;
    } else {
      throw std::invalid_argument("'" + token + "': unknown key (loss, delay_ms, jitter_ms, up)");
    }
  }
  Validate(out);
  p = out;
}

LinkModel::LinkModel(size_t ports, uint64_t seed)
    : links_(ports), last_due_ns_(ports, std::vector<int64_t>(ports, 0)), rng_(seed) {}

void LinkModel::Set(size_t port, const LinkParams& p) {
  Validate(p);
  links_.at(port) = p;
}

bool LinkModel::Lost(const LinkParams& p) { return !p.up || (p.loss > 0 && Uniform01(rng_) < p.loss); }

int64_t LinkModel::Delay(const LinkParams& p) {
  if (p.jitter_ns == 0) return p.delay_ns;
  const double j = (2.0 * Uniform01(rng_) - 1.0) * static_cast<double>(p.jitter_ns);
  return std::max<int64_t>(0, p.delay_ns + static_cast<int64_t>(j));
}

std::vector<Delivery> LinkModel::Route(size_t src, const uint8_t* frame, size_t frame_bytes, int64_t now_ns) {
  std::vector<Delivery> out;
  if (frame_bytes < 14 || src >= links_.size()) return out;
  const uint8_t* dst_mac = frame;
  Mac src_mac;
  std::copy(frame + 6, frame + 12, src_mac.begin());
  if (!(src_mac[0] & 1)) {
    auto it = std::find_if(learned_.begin(), learned_.end(), [&](const auto& e) { return e.first == src_mac; });
    if (it == learned_.end()) {
      learned_.emplace_back(src_mac, src);
    } else {
      it->second = src;
    }
  }
  std::vector<size_t> targets;
  if (IsBroadcast(dst_mac)) {
    for (size_t p = 0; p < links_.size(); ++p) if (p != src) targets.push_back(p);
  } else if (dst_mac[0] & 1) {
    if (IsIpMulticast(dst_mac) && !multicast_) {
      ++dropped_;
      return out;
    }
    for (size_t p = 0; p < links_.size(); ++p) if (p != src) targets.push_back(p);
  } else {
    auto it = std::find_if(learned_.begin(), learned_.end(),
                           [&](const auto& e) { return std::equal(e.first.begin(), e.first.end(), dst_mac); });
    if (it != learned_.end()) {
      if (it->second != src) targets.push_back(it->second);
    } else {
      for (size_t p = 0; p < links_.size(); ++p) if (p != src) targets.push_back(p);
    }
  }
  const LinkParams& up = links_[src];
  for (size_t dst : targets) {
    const LinkParams& down = links_[dst];
    if (Lost(up) || Lost(down)) {
      ++dropped_;
      continue;
    }
    int64_t due = now_ns + Delay(up) + Delay(down);
    due = std::max(due, last_due_ns_[src][dst]);
    last_due_ns_[src][dst] = due;
    out.push_back({dst, due});
  }
  return out;
}

}  // namespace swarm::vlab
