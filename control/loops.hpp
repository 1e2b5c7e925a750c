#pragma once
// The nine loops of a flight cascade (DESIGN.md section 3). Their names are fixed: they key
// the "controllers" object of gains files (DESIGN.md section 4), so never rename one.

#include <array>
#include <optional>
#include <string_view>

#include "enum_names.hpp"

namespace ladrc::control {

// Enumerator values index per-loop arrays (gains, states) in this order.
enum class Loop : int { kX, kY, kZ, kVx, kVy, kVz, kTheta, kPhi, kPsi };
inline constexpr int kLoopCount = 9;

inline constexpr std::array<Loop, kLoopCount> kAllLoops = {Loop::kX,  Loop::kY,     Loop::kZ,   Loop::kVx, Loop::kVy,
                                                           Loop::kVz, Loop::kTheta, Loop::kPhi, Loop::kPsi};

constexpr int loop_index(Loop loop) { return static_cast<int>(loop); }

// The names of the loops, in enumerator order (checked below).
inline constexpr EnumNames<Loop, kLoopCount> kLoopNames{{{Loop::kX, "x"},
                                                         {Loop::kY, "y"},
                                                         {Loop::kZ, "z"},
                                                         {Loop::kVx, "vx"},
                                                         {Loop::kVy, "vy"},
                                                         {Loop::kVz, "vz"},
                                                         {Loop::kTheta, "theta"},
                                                         {Loop::kPhi, "phi"},
                                                         {Loop::kPsi, "psi"}}};
static_assert(lists_in_enumerator_order(kLoopNames), "kLoopNames must list every loop in enumerator order");

constexpr const char* loop_name(Loop loop) { return name_of(kLoopNames, loop); }

// Order of the plant each loop controls: position and velocity loops see a first-order
// plant (x' = vx, vx' ~ g u_x, vz' ~ U1/m - g); the angle loops a second-order one (2.2).
constexpr int loop_order(Loop loop) { return loop == Loop::kTheta || loop == Loop::kPhi || loop == Loop::kPsi ? 2 : 1; }

constexpr std::optional<Loop> loop_from_name(std::string_view name) { return from_name(kLoopNames, name); }

}  // namespace ladrc::control
