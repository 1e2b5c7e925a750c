#pragma once
// The yaw rotation between the velocity loops and the attitude loops.

#include "sin_cos.hpp"

namespace ladrc::control {

// World-frame tilt commands (u_x, u_y) [rad] to attitude setpoints through the measured yaw
// psi [rad] (DESIGN.md section 3). The plant's small-angle translational dynamics are
//   ddx ~ g (theta cos psi + phi sin psi),  ddy ~ g (theta sin psi - phi cos psi),
// a reflection-rotation matrix that is its own inverse, hence
//   theta_ref = u_x cos psi + u_y sin psi,  phi_ref = u_x sin psi - u_y cos psi,
// which gives ddx ~ g u_x, ddy ~ g u_y at any yaw (at psi = 0: theta = u_x, phi = -u_y).
template <class T>
struct AttitudeSetpoint {
  T theta;
  T phi;
};

// sin and cos from control/sin_cos.hpp (the C library's for float).
template <class T>
AttitudeSetpoint<T> tilt_to_attitude(T u_x, T u_y, T psi) {
  const SinCosOf<T> yaw = sin_cos_of(psi);
  const T c = yaw.cos;
  const T s = yaw.sin;
  return {u_x * c + u_y * s, u_x * s - u_y * c};
}

}  // namespace ladrc::control
