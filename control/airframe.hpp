#pragma once
// The controller's nominal model of the aircraft: what the cascade's actuator limits, the vz
// loop's hover equilibrium, the inverse mixer and the fault processor are computed from. It
// is the model the gains were tuned against (a generated gains.hpp carries it as kAirframe),
// never the true plant a scenario flies.
//
// Header-only, standard library only, no allocation, no exceptions.

#include <cmath>
#include <type_traits>
#include <utility>

#include "cascade_limits.hpp"
#include "mixer.hpp"

namespace ladrc::control {

namespace airframe_detail {
// Whether an airframe struct has the idle speed: gains.hpp files written before it lack it.
template <class A, class = void>
struct HasRotorSpeedMin : std::false_type {};
template <class A>
struct HasRotorSpeedMin<A, std::void_t<decltype(std::declval<const A&>().rotor_speed_min)>> : std::true_type {};
}  // namespace airframe_detail

template <class T>
struct Airframe {
  T mass{};             // m [kg]
  T gravity{};          // g [m/s^2]
  T arm_length{};       // l [m], rotor to centre
  T thrust_coeff{};     // b = C_T [N s^2/rad^2]
  T torque_coeff{};     // d = C_M [N m s^2/rad^2]
  T inertia_x{};        // Jx [kg m^2]
  T inertia_y{};        // Jy [kg m^2]
  T inertia_z{};        // Jz [kg m^2]
  T rotor_speed_max{};  // w_max [rad/s], the upper clamp of the inverse mixer
  T rotor_speed_min{};  // w_min [rad/s], idle: the lower clamp of the inverse mixer; 0 = none

  // Any struct with the same field names (the generated header's Airframe is in double and
  // in the job's namespace, so it is a different type), converted field by field to T. A
  // struct without rotor_speed_min (a gains.hpp from before idle speeds) gets 0: no idle,
  // as it was tuned.
  template <class Other>
  static constexpr Airframe from(const Other& a) {
    T idle = T(0);
    if constexpr (airframe_detail::HasRotorSpeedMin<Other>::value) idle = T(a.rotor_speed_min);
    return {T(a.mass),      T(a.gravity),   T(a.arm_length), T(a.thrust_coeff),    T(a.torque_coeff),
            T(a.inertia_x), T(a.inertia_y), T(a.inertia_z),  T(a.rotor_speed_max), idle};
  }

  // True when every field is finite and > 0, except the idle speed: finite, >= 0 and below
  // w_max.
  bool valid() const {
    for (const T v :
         {mass, gravity, arm_length, thrust_coeff, torque_coeff, inertia_x, inertia_y, inertia_z, rotor_speed_max}) {
      if (!(std::isfinite(v) && v > T(0))) return false;
    }
    return std::isfinite(rotor_speed_min) && rotor_speed_min >= T(0) && rotor_speed_min < rotor_speed_max;
  }

  // U1 that balances gravity level [N]: the vz loop's equilibrium input.
  T hover_thrust() const { return mass * gravity; }

  MixerGeometry<T> mixer() const { return {thrust_coeff, torque_coeff, arm_length, rotor_speed_max, rotor_speed_min}; }

  // Envelope defaults of CascadeLimits; actuator limits are the largest commands the mixer
  // (DESIGN.md section 2) produces with every rotor in [0, w_max]: U1 = 4 b w_max^2;
  // (an idle speed leaves them as they are: the allocation's clamp is where it acts);
  // U2, U3 = 2 b l w_max^2 (two rotors full, two off); U4 = 2 d w_max^2.
  CascadeLimits<T> limits() const {
    CascadeLimits<T> l;
    const T w2 = rotor_speed_max * rotor_speed_max;
    l.thrust_max = T(4) * thrust_coeff * w2;
    l.roll_torque_max = T(2) * thrust_coeff * arm_length * w2;
    l.pitch_torque_max = l.roll_torque_max;
    l.yaw_torque_max = T(2) * torque_coeff * w2;
    return l;
  }
};

}  // namespace ladrc::control
