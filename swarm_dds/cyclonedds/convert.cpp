#include "swarm_dds/cyclonedds/convert.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <type_traits>

namespace swarm::dds::cyclone {
namespace {

// Enums have the same ordinals in the IDL, wire_types.h and both generators.
template <typename To, typename From>
To E(From v) {
  return static_cast<To>(static_cast<int32_t>(v));
}

// A sequence of the generated type that borrows `items` (scratch storage).
template <typename Seq, typename T>
void View(Seq& seq, std::vector<T>& items) {
  seq._maximum = static_cast<uint32_t>(items.size());
  seq._length = static_cast<uint32_t>(items.size());
  seq._buffer = items.empty() ? nullptr : items.data();
  seq._release = false;
}

// One field, plain -> generated (a borrowing view: see convert.h). Numbers
// and booleans are copied; a nested struct goes through its own ToGen.
template <typename W, typename G>
void Put(const W& in, G& out, Scratch& scratch) {
  if constexpr (std::is_enum_v<W>) {
    out = E<G>(in);
  } else if constexpr (std::is_arithmetic_v<W>) {
    out = in;
  } else {
    ToGen(in, out, scratch);
  }
}

// dds_write only reads the sample, so lending the std::string's buffer is safe.
void Put(const std::string& in, char*& out, Scratch&) { out = const_cast<char*>(in.c_str()); }

void Put(const wire::IrReadings& in, uint16_t (&out)[8], Scratch&) { std::copy(in.begin(), in.end(), out); }

void Put(const std::vector<std::string>& in, dds_sequence_string& out, Scratch& scratch) {
  scratch.strings.clear();
  for (const std::string& s : in) scratch.strings.push_back(const_cast<char*>(s.c_str()));
  View(out, scratch.strings);
}

// The generated structs live in scratch; their strings borrow the plain sample's.
void Put(const std::vector<wire::RobotCalibration>& in, dds_sequence_swarm_msg_RobotCalibration& out,
         Scratch& scratch) {
  scratch.calibrations.assign(in.size(), swarm_msg_RobotCalibration{});
  for (size_t i = 0; i < in.size(); ++i) ToGen(in[i], scratch.calibrations[i], scratch);
  View(out, scratch.calibrations);
}

// One field, generated -> plain (deep copies).
template <typename G, typename W>
void Get(const G& in, W& out) {
  if constexpr (std::is_enum_v<W>) {
    out = E<W>(in);
  } else if constexpr (std::is_arithmetic_v<W>) {
    out = in;
  } else {
    FromGen(in, out);
  }
}

void Get(char* in, std::string& out) { out = in != nullptr ? std::string(in) : std::string(); }

void Get(const uint16_t (&in)[8], wire::IrReadings& out) { std::copy(in, in + 8, out.begin()); }

template <typename Seq, typename W>
void Get(const Seq& in, std::vector<W>& out) {
  out.resize(in._length);
  for (uint32_t i = 0; i < in._length; ++i) Get(in._buffer[i], out[i]);
}

}  // namespace

// The generated C structs have a member per field, of the same name.
#define SWARM_TO_GEN(type, name, init) Put(in.name, out.name, scratch);
#define SWARM_FROM_GEN(type, name, init) Get(in.name, out.name);
#define SWARM_CONVERT(Name)                                                                  \
  void ToGen(const wire::Name& in, swarm_msg_##Name& out, Scratch& scratch) {                  \
    SWARM_FIELDS_##Name(SWARM_TO_GEN)                                                        \
  }                                                                                          \
  void FromGen(const swarm_msg_##Name& in, wire::Name& out) { SWARM_FIELDS_##Name(SWARM_FROM_GEN) }
SWARM_WIRE_STRUCTS(SWARM_CONVERT)
#undef SWARM_CONVERT
#undef SWARM_FROM_GEN
#undef SWARM_TO_GEN

}  // namespace swarm::dds::cyclone
