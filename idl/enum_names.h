// A name table for an enum class whose enumerators are 0, 1, ..., N-1: the
// enum <-> text mapping of every enum in the project (wire_names.h for the
// IDL's, and each folder's own enums beside their declarations).
//
//   inline constexpr auto kModeNames = MakeEnumNames<Mode>("real", "sim", "auto");
//   kModeNames.Name(Mode::kSim)      // "sim"
//   kModeNames.Parse("auto")         // Mode::kAuto; std::nullopt if no such name
//   kModeNames.ParseOrThrow(s, "mode")  // throws "unknown mode 'x' (expected real, sim or auto)"
//   kModeNames.Choices()             // "real, sim or auto" (for error messages)
//
// Header-only and vendor-free, like the wire types.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace swarm {

template <typename E, std::size_t N>
struct EnumNames {
  std::array<const char*, N> names;  // names[i] is the name of static_cast<E>(i)

  // The name of `v`; `fallback` for a value outside the enum (e.g. a
  // malformed integer read from the wire or a log).
  constexpr const char* Name(E v, const char* fallback = "?") const {
    const auto i = static_cast<std::size_t>(v);
    return i < N ? names[i] : fallback;
  }

  // The enumerator named exactly `name`, or nullopt.
  constexpr std::optional<E> Parse(std::string_view name) const {
    for (std::size_t i = 0; i < N; ++i) {
      if (name == names[i]) return static_cast<E>(i);
    }
    return std::nullopt;
  }

  // The enumerator named `name`; otherwise throws std::invalid_argument
  // "unknown <what> '<name>' (expected a, b or c)".
  E ParseOrThrow(std::string_view name, std::string_view what) const {
    if (const std::optional<E> v = Parse(name)) return *v;
    throw std::invalid_argument("unknown " + std::string(what) + " '" + std::string(name) + "' (expected " +
                                Choices() + ")");
  }

  // Every name, for an error message: "a, b or c".
  std::string Choices(std::string_view last_separator = " or ") const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) out += i + 1 == N ? std::string(last_separator) : std::string(", ");
      out += names[i];
    }
    return out;
  }

  static constexpr std::size_t size() { return N; }
};

template <typename E, typename... Names>
constexpr EnumNames<E, sizeof...(Names)> MakeEnumNames(Names... names) {
  return {{names...}};
}

}  // namespace swarm
