// The names of the IDL's enumerators, one table per enum, from the lists in
// wire_enums.h: the IDL enumerator without its prefix, upper case
// ("OBSTACLE_CONFIRMED" for EV_OBSTACLE_CONFIRMED). The log, params_json,
// summary.json, `swarm-gs echo` and the reports write these; a trial spec and
// the controller's text events spell them in lower case (LowerName).
//
//   wire::EnumName(wire::EventKind::kPointStored)   // "POINT_STORED"
//   wire::kEventKindNames.Parse("POINT_STORED")     // EventKind::kPointStored
//   wire::LowerName(wire::FsmState::kMoving)        // "moving"
#pragma once

#include <array>
#include <cctype>
#include <string>
#include <string_view>
#include <type_traits>

#include "idl/enum_names.h"
#include "idl/wire_enums.h"
#include "idl/wire_types.h"

namespace swarm::wire {

// k<Enum>Names for every IDL enum; EnumName and NamesOf overloaded on each
// (for code that goes over every field of a struct, wire::ForEachField, or is
// written for any enum).
#define SWARM_WIRE_ENUM_NAME(cpp, idl) #idl,
#define SWARM_WIRE_ENUM_COUNT(cpp, idl) +1
#define SWARM_WIRE_NAME_TABLE(Enum)                                                                  \
  inline constexpr EnumNames<Enum, 0 SWARM_ENUM_##Enum(SWARM_WIRE_ENUM_COUNT)> k##Enum##Names{       \
      {SWARM_ENUM_##Enum(SWARM_WIRE_ENUM_NAME)}};                                                    \
  inline constexpr const auto& NamesOf(Enum) { return k##Enum##Names; }                             \
  inline const char* EnumName(Enum v, const char* fallback = "INVALID") { return k##Enum##Names.Name(v, fallback); }
SWARM_WIRE_ENUMS(SWARM_WIRE_NAME_TABLE)
#undef SWARM_WIRE_NAME_TABLE
#undef SWARM_WIRE_ENUM_COUNT
#undef SWARM_WIRE_ENUM_NAME

// EnumName in lower case ("moving", "obstacle_confirmed"); "?" outside the enum.
template <typename E>
std::string_view LowerName(E v) {
  using Table = std::remove_cvref_t<decltype(NamesOf(E{}))>;
  static const std::array<std::string, Table::size()> lower = [] {
    std::array<std::string, Table::size()> out;
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i] = NamesOf(E{}).names[i];
      for (char& c : out[i]) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
  }();
  const auto i = static_cast<std::size_t>(v);
  return i < lower.size() ? std::string_view(lower[i]) : std::string_view("?");
}

}  // namespace swarm::wire
