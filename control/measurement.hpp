#pragma once
// What a cascade reads and writes each period: the measured state (DESIGN.md section 2
// order), the references, and the commands for the mixer with the inner setpoints that led
// to them (for traces).

#include <array>

namespace ladrc::control {

// Index into Measurement; same order as the plant state X (DESIGN.md section 2).
enum MeasIndex : int { kPhi = 0, kDphi, kTheta, kDtheta, kPsi, kDpsi, kX, kDx, kY, kDy, kZ, kDz };

// Measured state: angles [rad], rates [rad/s], positions [m] (world, z up), velocities [m/s].
template <class T>
using Measurement = std::array<T, 12>;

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
