// Test-only little-endian byte writer for building Tracker datagrams byte by
// byte from the documented layout (docs/epuck.md), independently of the parser.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace swarm::vicon::testing {

class Bytes {
 public:
  Bytes& U8(uint8_t v) {
    b_.push_back(v);
    return *this;
  }
  Bytes& U16(uint16_t v) {
    b_.push_back(static_cast<uint8_t>(v & 0xff));
    b_.push_back(static_cast<uint8_t>(v >> 8));
    return *this;
  }
  Bytes& U32(uint32_t v) {
    for (int i = 0; i < 4; ++i) b_.push_back(static_cast<uint8_t>((v >> (8 * i)) & 0xff));
    return *this;
  }
  Bytes& F64(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    for (int i = 0; i < 8; ++i) b_.push_back(static_cast<uint8_t>((bits >> (8 * i)) & 0xff));
    return *this;
  }
  // Exactly `width` bytes: the text, then NUL padding (no NUL if it fills the width).
  Bytes& Name(const std::string& text, size_t width = 24) {
    for (size_t i = 0; i < width; ++i) b_.push_back(i < text.size() ? static_cast<uint8_t>(text[i]) : 0);
    return *this;
  }
  // A full object item: id 0, size 72, name, translation (mm), rotation (rad).
  Bytes& Object(const std::string& name, double tx, double ty, double tz, double rx, double ry, double rz) {
    U8(0).U16(72).Name(name).F64(tx).F64(ty).F64(tz).F64(rx).F64(ry).F64(rz);
    return *this;
  }
  const std::vector<uint8_t>& bytes() const { return b_; }
  std::vector<uint8_t>& mutable_bytes() { return b_; }
  size_t size() const { return b_.size(); }

 private:
  std::vector<uint8_t> b_;
};

}  // namespace swarm::vicon::testing
