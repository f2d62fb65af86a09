// Parser for the Vicon Tracker "UDP object stream" datagram (docs/epuck.md).
//
// Layout (little-endian, packed; every field read byte by byte, no casts):
//   0   uint32 frame number
//   4   uint8  items in block
//   5   items, each: uint8 item id, uint16 item data size, then `size` bytes.
//       Item id 0 is an object (size 72): 24-byte NUL-padded name,
//       translation x, y, z (3 doubles, mm), rotation x, y, z (3 doubles,
//       rad, Vicon "Euler XYZ", see rotation.h).
//
// One frame may come in several datagrams carrying the same frame number.
// Units here are the wire's (mm, rad); conversion to SI happens in
// pose_assembler.h. The parser is pure (no I/O, no clock, no allocation
// beyond the caller's vector) so it can be fuzzed and benchmarked alone.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "idl/enum_names.h"

namespace swarm::vicon {

inline constexpr size_t kDatagramHeaderBytes = 5;   // frame number + item count
inline constexpr size_t kItemHeaderBytes = 3;       // id + data size
inline constexpr uint16_t kObjectDataBytes = 72;    // name 24 + 6 doubles
inline constexpr size_t kObjectNameBytes = 24;
inline constexpr uint8_t kItemIdObject = 0;
inline constexpr size_t kMaxTrackerDatagramBytes = 1024;  // Tracker never sends more
// A frame number this far below the newest one means Tracker restarted its
// numbering (new capture), not a late datagram.
inline constexpr uint64_t kFrameResetThreshold = 1000;

// One object item as Tracker sent it (wire units).
struct TrackerObject {
  std::string name;                        // without the NUL padding
  std::array<double, 3> translation_mm{};  // mocap frame, millimetres
  std::array<double, 3> rotation_rad{};    // Vicon Euler XYZ, radians
};

// Why a whole datagram was rejected. Items parsed before the problem are
// not kept: once a size field is inconsistent nothing after it (or before
// it) can be trusted to be aligned.
enum class DatagramError {
  kNone,
  kTooShort,     // fewer than the 5 header bytes
  kTruncated,    // an item header or item data runs past the end (incl. lying sizes)
};
inline constexpr auto kDatagramErrorNames = MakeEnumNames<DatagramError>("none", "too_short", "truncated");

// Per-item problems: the item is dropped, the rest of the datagram is kept.
struct ItemDrops {
  uint32_t unknown_id = 0;       // item id != 0: skipped by its size (not an error)
  uint32_t bad_object_size = 0;  // id 0 with data size != 72
  uint32_t bad_name = 0;         // no NUL in 24 bytes, empty, or non-printable bytes
  uint32_t non_finite = 0;       // NaN or infinite translation / rotation
  uint32_t Total() const { return bad_object_size + bad_name + non_finite; }
};

struct ParsedDatagram {
  uint32_t frame_number = 0;
  uint8_t declared_items = 0;    // the header's "items in block"
  DatagramError error = DatagramError::kNone;
  size_t trailing_bytes = 0;     // bytes after the last declared item (ignored)
  ItemDrops drops;
  std::vector<TrackerObject> objects;  // valid objects, in datagram order
};

// Parses `bytes` into `out` (cleared first; its vector capacity is reused).
// Never reads outside `bytes`, never throws for any input.
void ParseTrackerDatagram(std::span<const uint8_t> bytes, ParsedDatagram& out);

}  // namespace swarm::vicon
