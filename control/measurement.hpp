#pragma once
// What a cascade reads and writes each period: the measured state (DESIGN.md section 2
// order), the references, and the commands for the mixer with the inner setpoints that led
// to them (for traces).

#include <array>

namespace ladrc::control {

// The measured state the cascades read each period, by name (DESIGN.md section 2):
// angles [rad] and rates [rad/s] of roll phi, pitch theta, yaw psi; world-frame position [m]
// and velocity [m/s], z up.
template <class T>
struct Measurement {
  T phi{}, dphi{}, theta{}, dtheta{}, psi{}, dpsi{};
  T x{}, dx{}, y{}, dy{}, z{}, dz{};
};

// From a vector in the plant's state order (phi, dphi, theta, dtheta, psi, dpsi, x, dx, y, dy,
// z, dz), as a simulator or an estimator that stores the state as an array holds it.
template <class T>
constexpr Measurement<T> measurement_from_state(const std::array<T, 12>& s) {
  return {s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8], s[9], s[10], s[11]};
}

template <class T>
struct Setpoint {
  T x{}, y{}, z{};  // position references [m], world frame, z up
  T psi{};          // yaw reference [rad]
  // Attitude mode (the paper's rectangular-wave attitude test): phi and theta references
  // [rad] go straight to the angle loops; the x, y, vx, vy loops are not stepped (their
  // observers keep their last state). z and psi stay under control.
  bool attitude_mode = false;
  T phi{}, theta{};
};

template <class T>
struct CascadeCommand {
  std::array<T, 4> U{};            // U1 total thrust [N]; U2 roll, U3 pitch, U4 yaw torque [N m]
  T vx_ref{}, vy_ref{}, vz_ref{};  // velocity setpoints from the position loops [m/s]
  T ux{}, uy{};                    // world-frame tilt commands from vx, vy [rad]
  T theta_ref{}, phi_ref{};        // attitude setpoints after the yaw rotation [rad]
};

}  // namespace ladrc::control
