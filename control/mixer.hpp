#pragma once
// The mixer of paper (2.4) both ways: per-rotor thrust squares s_i to the body commands U
// (what the rotors deliver: the plant, and the fault processor's model of healthy rotors),
// and its inverse, the control allocation from U to w_i^2, clamped to what the motors give.
// Rotor 1 front-right in the paper's oblique cross; the signs below are the design's and
// define the convention for everything else.
//
//   U1 = b (s1 + s2 + s3 + s4)         U2 = b l (s1 - s2 - s3 + s4)
//   U3 = b l (-s1 - s2 + s3 + s4)      U4 = d (-s1 + s2 - s3 + s4)
// and, with S = U1/b, R = U2/(b l), P = U3/(b l), Y = U4/d, the inverse
//   s1 = (S + R - P - Y)/4   s2 = (S - R - P + Y)/4
//   s3 = (S - R + P - Y)/4   s4 = (S + R + P + Y)/4
//
// The geometry is in the scalar T (float or double); the values may be of another type V
// (a simulator's lane type, control/scalar_ops.hpp), default T, with the same operations in
// the same order, so that any V gives per element the bits of T.
//
// Header-only, standard library only, no allocation.

#include <array>
#include <type_traits>

#include "scalar_ops.hpp"

namespace ladrc::control {

template <class T>
struct MixerGeometry {
  T thrust_coeff;     // b = C_T [N s^2/rad^2]
  T torque_coeff;     // d = C_M [N m s^2/rad^2]
  T arm_length;       // l [m]
  T rotor_speed_max;  // w_max [rad/s]
  // w_min [rad/s], idle: a spinning motor's lowest speed (ESCs keep armed rotors turning).
  // 0 = none, the paper's model.
  T rotor_speed_min{};
};

namespace mixer_detail {
// A float geometry never meets double values (or the reverse): the results would round
// differently from either runtime's.
template <class T, class V>
inline constexpr bool kSameScalar = !std::is_floating_point_v<V> || std::is_same_v<T, V>;
}  // namespace mixer_detail

// The command axes of U (thrust, roll, pitch, yaw), and the sign with which each reaches each
// rotor in inverse_mix: rotor i's share of axis k is kAxisSigns[k][i] / 4. The four rows are
// orthogonal, so any change of the four rotors splits into one part per axis whose squares
// add up to the whole change's.
inline constexpr int kCommandAxes = 4;
inline constexpr std::array<std::array<double, 4>, kCommandAxes> kAxisSigns{{{1.0, 1.0, 1.0, 1.0},      // S: thrust
                                                                             {1.0, -1.0, -1.0, 1.0},    // R: roll
                                                                             {-1.0, -1.0, 1.0, 1.0},    // P: pitch
                                                                             {-1.0, 1.0, -1.0, 1.0}}};  // Y: yaw

// Thrust squares s_i = alpha_i w_i^2 [rad^2/s^2] to U [N, N m, N m, N m] (2.4).
template <class T, class V = T>
inline std::array<V, 4> mix(const MixerGeometry<T>& g, const std::array<V, 4>& s) {
  static_assert(mixer_detail::kSameScalar<T, V>, "geometry and values in one scalar type");
  const T b = g.thrust_coeff;
  const T bl = b * g.arm_length;
  const T d = g.torque_coeff;
  return {b * (s[0] + s[1] + s[2] + s[3]), bl * (s[0] - s[1] - s[2] + s[3]), bl * (-s[0] - s[1] + s[2] + s[3]),
          d * (-s[0] + s[1] - s[2] + s[3])};
}

// Unclamped w_i^2 [rad^2/s^2] that produce U exactly; entries may be negative.
template <class T, class V = T>
inline std::array<V, 4> inverse_mix(const MixerGeometry<T>& g, const std::array<V, 4>& u) {
  static_assert(mixer_detail::kSameScalar<T, V>, "geometry and values in one scalar type");
  const V s = u[0] / g.thrust_coeff;
  const V r = u[1] / (g.thrust_coeff * g.arm_length);
  const V p = u[2] / (g.thrust_coeff * g.arm_length);
  const V y = u[3] / g.torque_coeff;
  const T quarter = T(0.25);
  return {quarter * (s + r - p - y), quarter * (s - r - p + y), quarter * (s - r + p - y), quarter * (s + r + p + y)};
}

// w_i^2 clamped to [w_min^2, w_max^2]: the motors neither reverse, nor fall below idle, nor
// exceed their limit. With w_min = 0 the lower bound is +0, the paper's [0, w_max^2].
template <class T, class V = T>
inline std::array<V, 4> clamp_rotor_squares(const MixerGeometry<T>& g, std::array<V, 4> squares) {
  static_assert(mixer_detail::kSameScalar<T, V>, "geometry and values in one scalar type");
  const T lower = g.rotor_speed_min * g.rotor_speed_min;
  const T upper = g.rotor_speed_max * g.rotor_speed_max;
  for (V& s : squares) s = clamp(s, V(lower), V(upper));
  return squares;
}

}  // namespace ladrc::control
