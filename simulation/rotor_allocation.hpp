#pragma once
// From the commands that reach the mixer to the rotor speeds the plant holds over a period,
// once for the scalar loop (simulation/closed_loop.hpp, V = double) and the lane flight
// (simulation/batched_rollout.cpp, V = lanes::Lanes):
//   s = clamp(P_A^-1 U, 0, w_max^2)    inverse mixer with the nominal geometry (control/mixer.hpp)
//   w = sqrt(s)                         rotor speeds [rad/s]
//   saturated = some s_i was clamped    (the metrics' saturation fraction)

#include <array>
#include <cmath>

#include "control/mixer.hpp"
#include "control/scalar_ops.hpp"

namespace ladrc::simulation {

template <class V>
struct RotorAllocation {
  std::array<V, 4> squares;  // w_i^2 after the clamp [rad^2/s^2]
  std::array<V, 4> speeds;   // w_i [rad/s]
  control::MaskOf<V> saturated;
};

template <class V>
inline RotorAllocation<V> allocate_rotors(const control::MixerGeometry<double>& mixer,
                                          const std::array<V, 4>& command) {
  using std::sqrt;
  const std::array<V, 4> raw = control::inverse_mix(mixer, command);
  RotorAllocation<V> a{control::clamp_rotor_squares(mixer, raw), {}, control::MaskOf<V>(false)};
  for (int i = 0; i < 4; ++i) {
    a.saturated = a.saturated | (a.squares[i] != raw[i]);
    a.speeds[i] = sqrt(a.squares[i]);
  }
  return a;
}

}  // namespace ladrc::simulation
