#pragma once
// An enum's spellings as one constexpr table of {value, name}, so that a value is spelled in
// exactly one place and its parser, its printer and the "expected one of ..." of an error
// message cannot drift apart (a switch per direction could). Names in these tables key files
// (gains.json, job files, metrics), so a shipped name is never changed.
//
//   inline constexpr EnumNames<Loop, 2> kNames{{{Loop::kX, "x"}, {Loop::kY, "y"}}};
//   name_of(kNames, Loop::kY) == "y";  from_name(kNames, "x") == Loop::kX
//
// Standard library only and C++17, like the rest of the installed runtime; nothing allocates.
// Lookups are linear: the tables hold a handful of entries and are read at configuration
// time, never in a control step.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace ladrc::control {

template <typename E>
struct EnumName {
  E value;
  const char* name;
};

template <typename E, std::size_t N>
using EnumNames = std::array<EnumName<E>, N>;

// The table's name of `value`; "" for a value the table does not list, which a complete
// table (see lists_in_enumerator_order) never meets.
template <typename E, std::size_t N>
constexpr const char* name_of(const EnumNames<E, N>& table, E value) noexcept {
  for (const EnumName<E>& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "";
}

// The value spelled exactly `name` (case-sensitive), or nullopt.
template <typename E, std::size_t N>
constexpr std::optional<E> from_name(const EnumNames<E, N>& table, std::string_view name) noexcept {
  for (const EnumName<E>& entry : table) {
    if (name == entry.name) return entry.value;
  }
  return std::nullopt;
}

// True when entry i holds the enumerator of value i: for an enum numbered 0, 1, ... whose
// values index arrays, a table of N entries in that order lists every enumerator once.
// Meant for a static_assert beside the table.
template <typename E, std::size_t N>
constexpr bool lists_in_enumerator_order(const EnumNames<E, N>& table) noexcept {
  for (std::size_t i = 0; i < N; ++i) {
    if (static_cast<std::size_t>(table[i].value) != i) return false;
  }
  return true;
}

}  // namespace ladrc::control
