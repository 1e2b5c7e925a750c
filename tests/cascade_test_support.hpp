#pragma once
// What the LADRC and the PID cascade tests fly (ladrc_cascade_test.cpp, pid_cascade_test.cpp):
// one table of paper-like gains for both cascades on Table 1's airframe, configured through
// control/airframe_config.hpp as the simulator's are; a hover measurement and a cascade's first
// command; the flight that drives every loop into its clamp, with the check that every
// command stays inside the limits; and a gain set in float for the firmware build.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "control/airframe_config.hpp"
#include "control/cascade_limits.hpp"
#include "control/loops.hpp"
#include "control/measurement.hpp"
#include "table1_constants.hpp"

namespace ladrc::testing {

// The gains of one loop in each cascade.
struct PaperLikeGains {
  control::Loop loop;
  control::LadrcGains<double> ladrc;  // b0, w0, wc
  control::PidGains<double> pid;      // kp, ki, kd
};

// LADRC: the outer observers stay below the inner loops' bandwidth: a vx observer at w0 = 20
// against an attitude loop at wc = 15 chases the attitude lag as a disturbance and
// limit-cycles. PID: roughly pole-placed on the nominal model: angle loops J (wn^2, 2 wn) at
// wn = 15, etc.
inline const std::array<PaperLikeGains, control::kLoopCount> kPaperLikeGains = {{
    {control::Loop::kX, {1.0, 3.0, 0.6}, {0.6, 0.05, 0.0}},
    {control::Loop::kY, {1.0, 3.0, 0.6}, {0.6, 0.05, 0.0}},
    {control::Loop::kZ, {1.0, 10.0, 2.0}, {1.5, 0.1, 0.0}},
    {control::Loop::kVx, {table1::kG, 6.0, 2.0}, {2.0 / table1::kG, 0.4 / table1::kG, 0.02 / table1::kG}},
    {control::Loop::kVy, {table1::kG, 6.0, 2.0}, {2.0 / table1::kG, 0.4 / table1::kG, 0.02 / table1::kG}},
    {control::Loop::kVz,
     {1.0 / table1::kMass, 40.0, 8.0},
     {4.0 * table1::kMass, 1.0 * table1::kMass, 0.02 * table1::kMass}},
    {control::Loop::kTheta,
     {1.0 / table1::kJy, 100.0, 15.0},
     {225.0 * table1::kJy, 20.0 * table1::kJy, 30.0 * table1::kJy}},
    {control::Loop::kPhi,
     {1.0 / table1::kJx, 100.0, 15.0},
     {225.0 * table1::kJx, 20.0 * table1::kJx, 30.0 * table1::kJx}},
    {control::Loop::kPsi, {1.0 / table1::kJz, 60.0, 8.0}, {64.0 * table1::kJz, 5.0 * table1::kJz, 16.0 * table1::kJz}},
}};

// One cascade's column of kPaperLikeGains, indexed by loop_index.
template <class Gains>
std::array<Gains, control::kLoopCount> paper_like_gains(Gains PaperLikeGains::*cascade) {
  std::array<Gains, control::kLoopCount> gains{};
  for (const PaperLikeGains& row : kPaperLikeGains) gains[control::loop_index(row.loop)] = row.*cascade;
  return gains;
}

// Both cascades on Table 1's airframe at its 10 ms period.
inline control::CascadeConfig<double> paper_like_ladrc_config() {
  return control::ladrc_cascade_config(table1::airframe<double>(), paper_like_gains(&PaperLikeGains::ladrc),
                                       table1::kTs);
}
inline control::PidCascadeConfig<double> paper_like_pid_config() {
  return control::pid_cascade_config(table1::airframe<double>(), paper_like_gains(&PaperLikeGains::pid), table1::kTs);
}

// Level and still at (x, y, z) [m] with yaw psi [rad].
inline control::Measurement<double> hover_at(double x, double y, double z, double psi) {
  control::Measurement<double> m{};
  m.x = x;
  m.y = y;
  m.z = z;
  m.psi = psi;
  return m;
}

// The first command of a configured cascade whose observers start at y.
template <class Cascade>
control::CascadeCommand<double> first_command(const Cascade& cascade, const control::Measurement<double>& y,
                                              const control::Setpoint<double>& r) {
  auto s = cascade.initial_state(y);
  return cascade.step(s, y, r);
}

// Attitude mode (the paper's rectangular-wave attitude test): theta and phi [rad] straight to
// the angle loops, z [m] and psi [rad] still held; x and y [m], which the cascade must then
// ignore, as given.
inline control::Setpoint<double> attitude_setpoint(double x, double y, double z, double psi, double theta, double phi) {
  control::Setpoint<double> r{x, y, z, psi};
  r.attitude_mode = true;
  r.theta = theta;
  r.phi = phi;
  return r;
}

// Period k of a flight with huge errors in every loop: every measurement swings between
// +-1e3 (1 + i) every 50 periods, and the references ask for 1e6 m and 1e3 rad the other way.
struct HugeErrorPeriod {
  control::Measurement<double> y;
  control::Setpoint<double> r;
};

inline HugeErrorPeriod huge_error_period(int k) {
  const double sign = (k / 50) % 2 == 0 ? 1.0 : -1.0;
  HugeErrorPeriod p;
  std::array<double, 12> y{};
  for (int i = 0; i < 12; ++i) y[i] = sign * 1e3 * (1 + i);
  p.y = control::measurement_from_state(y);
  p.r = {-sign * 1e6, sign * 1e6, -sign * 1e6, sign * 1e3};
  return p;
}

// Every setpoint and command of one period within its clamp: the velocity setpoints, the
// world-frame tilt, the thrust in [0, thrust_max] and each torque.
inline void expect_within_limits(const control::CascadeCommand<double>& cmd,
                                 const control::CascadeLimits<double>& lim) {
  EXPECT_LE(std::abs(cmd.vx_ref), lim.horizontal_speed_max);
  EXPECT_LE(std::abs(cmd.vy_ref), lim.horizontal_speed_max);
  EXPECT_LE(std::abs(cmd.vz_ref), lim.vertical_speed_max);
  EXPECT_LE(std::abs(cmd.ux), lim.tilt_max);
  EXPECT_LE(std::abs(cmd.uy), lim.tilt_max);
  EXPECT_GE(cmd.U[0], 0.0);
  EXPECT_LE(cmd.U[0], lim.thrust_max);
  EXPECT_LE(std::abs(cmd.U[1]), lim.roll_torque_max);
  EXPECT_LE(std::abs(cmd.U[2]), lim.pitch_torque_max);
  EXPECT_LE(std::abs(cmd.U[3]), lim.yaw_torque_max);
}

// A gain set in float, field by field: the three gains of each loop (LADRC b0, w0, wc or
// PID kp, ki, kd) in their declared order.
template <template <class> class Gains>
std::array<Gains<float>, control::kLoopCount> in_float(const std::array<Gains<double>, control::kLoopCount>& gains) {
  std::array<Gains<float>, control::kLoopCount> f{};
  for (int i = 0; i < control::kLoopCount; ++i) {
    const auto& [a, b, c] = gains[i];
    f[i] = {static_cast<float>(a), static_cast<float>(b), static_cast<float>(c)};
  }
  return f;
}

}  // namespace ladrc::testing
