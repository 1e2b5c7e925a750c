#pragma once
// Control allocation: the inverse of the mixer (paper (2.4)), from body commands U to
// per-rotor thrust squares w_i^2, clamped to what the motors can give.
//
// With S = U1/b, R = U2/(b l), P = U3/(b l), Y = U4/d the rows of P_A invert to
//   s1 = (S + R - P - Y)/4   s2 = (S - R - P + Y)/4
//   s3 = (S - R + P - Y)/4   s4 = (S + R + P + Y)/4

#include <algorithm>
#include <array>

namespace ladrc::control {

template <class T>
struct MixerGeometry {
  T thrust_coeff;     // b = C_T [N s^2/rad^2]
  T torque_coeff;     // d = C_M [N m s^2/rad^2]
  T arm_length;       // l [m]
  T rotor_speed_max;  // w_max [rad/s]
};

// Unclamped w_i^2 [rad^2/s^2] that produce U exactly; entries may be negative.
template <class T>
std::array<T, 4> inverse_mix(const MixerGeometry<T>& g, const std::array<T, 4>& u) {
  const T s = u[0] / g.thrust_coeff;
  const T r = u[1] / (g.thrust_coeff * g.arm_length);
  const T p = u[2] / (g.thrust_coeff * g.arm_length);
  const T y = u[3] / g.torque_coeff;
  const T quarter = T(0.25);
  return {quarter * (s + r - p - y), quarter * (s - r - p + y), quarter * (s - r + p - y), quarter * (s + r + p + y)};
}

// w_i^2 clamped to [0, w_max^2]: the motors neither reverse nor exceed their limit.
template <class T>
std::array<T, 4> clamp_rotor_squares(const MixerGeometry<T>& g, std::array<T, 4> squares) {
  const T upper = g.rotor_speed_max * g.rotor_speed_max;
  for (T& s : squares) s = std::clamp(s, T(0), upper);
  return squares;
}

}  // namespace ladrc::control
