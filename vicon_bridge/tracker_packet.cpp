#include "vicon_bridge/tracker_packet.h"

#include <bit>
#include <cmath>
#include <cstring>

namespace swarm::vicon {
namespace {

// Little-endian readers. The caller has checked the bounds.
uint16_t ReadU16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

uint32_t ReadU32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

double ReadF64(const uint8_t* p) {
  uint64_t bits = 0;
  for (int i = 7; i >= 0; --i) bits = (bits << 8) | p[i];
  return std::bit_cast<double>(bits);
}

// Tracker pads names with NUL; a name filling all 24 bytes has no terminator
// and is treated as corrupt rather than guessed at. Printable ASCII only, so a
// name is safe in logs, DDS keys and SQLite.
bool ReadName(const uint8_t* p, std::string& name) {
  const void* nul = std::memchr(p, 0, kObjectNameBytes);
  if (nul == nullptr) return false;
  const size_t length = static_cast<size_t>(static_cast<const uint8_t*>(nul) - p);
  if (length == 0) return false;
  for (size_t i = 0; i < length; ++i) {
    if (p[i] < 0x20 || p[i] > 0x7e) return false;
  }
  name.assign(reinterpret_cast<const char*>(p), length);
  return true;
}

}  // namespace

void ParseTrackerDatagram(std::span<const uint8_t> bytes, ParsedDatagram& out) {
  out.frame_number = 0;
  out.declared_items = 0;
  out.error = DatagramError::kNone;
  out.trailing_bytes = 0;
  out.drops = ItemDrops{};
  out.objects.clear();

  if (bytes.size() < kDatagramHeaderBytes) {
    out.error = DatagramError::kTooShort;
    return;
  }
  const uint8_t* data = bytes.data();
  const size_t size = bytes.size();
  out.frame_number = ReadU32(data);
  out.declared_items = data[4];

  // Pass 1: walk the item headers. Any item that does not fit rejects the
  // datagram, so pass 2 never has to check bounds again.
  size_t offset = kDatagramHeaderBytes;
  for (unsigned i = 0; i < out.declared_items; ++i) {
    if (size - offset < kItemHeaderBytes) {
      out.error = DatagramError::kTruncated;
      return;
    }
    const size_t item_size = ReadU16(data + offset + 1);
    if (size - offset - kItemHeaderBytes < item_size) {
      out.error = DatagramError::kTruncated;
      return;
    }
    offset += kItemHeaderBytes + item_size;
  }
  out.trailing_bytes = size - offset;

  // Pass 2: decode the objects.
  offset = kDatagramHeaderBytes;
  for (unsigned i = 0; i < out.declared_items; ++i) {
    const uint8_t id = data[offset];
    const uint16_t item_size = ReadU16(data + offset + 1);
    const uint8_t* item = data + offset + kItemHeaderBytes;
    offset += kItemHeaderBytes + item_size;

    if (id != kItemIdObject) {
      ++out.drops.unknown_id;
      continue;
    }
    if (item_size != kObjectDataBytes) {
      ++out.drops.bad_object_size;
      continue;
    }
    TrackerObject& object = out.objects.emplace_back();
    if (!ReadName(item, object.name)) {
      ++out.drops.bad_name;
      out.objects.pop_back();
      continue;
    }
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      object.translation_mm[k] = ReadF64(item + kObjectNameBytes + 8 * k);
      object.rotation_rad[k] = ReadF64(item + kObjectNameBytes + 24 + 8 * k);
      finite = finite && std::isfinite(object.translation_mm[k]) && std::isfinite(object.rotation_rad[k]);
    }
    if (!finite) {
      ++out.drops.non_finite;
      out.objects.pop_back();
    }
  }
}

}  // namespace swarm::vicon
