#pragma once
// The three tunables of one LADRC loop (DESIGN.md section 3) and the choice of how its
// observer is discretised.

#include "enum_names.hpp"

namespace ladrc::control {

// One loop's gains. The plant is taken as y^(n) = f + b0 u with f the total disturbance.
template <class T>
struct LadrcGains {
  T b0;  // nominal input gain [units of y^(n) per unit of u]; must be > 0
  T w0;  // observer bandwidth [rad/s]: all observer poles at -w0, paper (3.3)-(3.4)
  T wc;  // controller bandwidth [rad/s]: all closed-loop poles at -wc
};

// How the continuous ESO of paper (3.2) becomes a difference equation.
//   kZeroOrderHold: exact ZOH discretisation in current-estimator form (Miklosovic, Radke,
//     Gao, ACC 2006); observer poles exactly at exp(-w0 Ts), stable for every w0 Ts > 0.
//     The default everywhere.
//   kEuler: forward Euler of (3.2); observer alone stable only for w0 Ts < 2 and, joined to
//     a sampled plant, much earlier (DESIGN.md section 3). Kept for comparison.
enum class EsoDiscretisation { kZeroOrderHold, kEuler };
// Job files, gains.json and `simulate --eso` spell the discretisation so ("eso": "zoh").
inline constexpr EnumNames<EsoDiscretisation, 2> kEsoDiscretisationNames{
    {{EsoDiscretisation::kZeroOrderHold, "zoh"}, {EsoDiscretisation::kEuler, "euler"}}};

}  // namespace ladrc::control
