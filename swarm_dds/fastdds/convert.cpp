#include "swarm_dds/fastdds/convert.h"

#include <cstdint>
#include <type_traits>
#include <vector>

namespace swarm::dds::fast {
namespace {

// One field, either way. Enums have the same ordinals in the IDL,
// wire_types.h and both generators; a nested struct goes through its own
// ToGen / FromGen.
template <typename From, typename To>
void Copy(const From& from, To& to) {
  if constexpr (std::is_enum_v<From>) {
    to = static_cast<To>(static_cast<int32_t>(from));
  } else if constexpr (std::is_assignable_v<To&, const From&>) {
    to = from;
  } else if constexpr (requires { ToGen(from, to); }) {
    ToGen(from, to);
  } else {
    FromGen(from, to);
  }
}

template <typename From, typename To>
void Copy(const std::vector<From>& from, std::vector<To>& to) {
  to.resize(from.size());
  for (size_t i = 0; i < from.size(); ++i) Copy(from[i], to[i]);
}

}  // namespace

// The generated types have an accessor per field: name() returns a
// reference, so every field of the list is copied the same way.
#define SWARM_TO_GEN(type, name, init) Copy(in.name, out.name());
#define SWARM_FROM_GEN(type, name, init) Copy(in.name(), out.name);
#define SWARM_CONVERT(Name)                                                                           \
  void ToGen(const wire::Name& in, msg::Name& out) { SWARM_FIELDS_##Name(SWARM_TO_GEN) }             \
  void FromGen(const msg::Name& in, wire::Name& out) { SWARM_FIELDS_##Name(SWARM_FROM_GEN) }
SWARM_WIRE_STRUCTS(SWARM_CONVERT)
#undef SWARM_CONVERT
#undef SWARM_FROM_GEN
#undef SWARM_TO_GEN

}  // namespace swarm::dds::fast
