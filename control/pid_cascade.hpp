#pragma once
// The paper's PID baseline: the same nine-loop cascade, limits, yaw rotation and API as
// LadrcCascade (control/ladrc_cascade.hpp), with a PID per loop in place of each LADRC.
//
// Per loop, with e = r - y and derivative on the measurement (no derivative kick on steps):
//   u = clamp(offset + kp e + I - kd dy/dt, u_min, u_max),   I(k) = I(k-1) + ki Ts e(k)
//   offset = hover_thrust for vz (so that zero error hovers), 0 elsewhere.
//   dy/dt: position loops use the measured velocity (dx, dy, dz); angle loops the measured
//   rate (dphi, dtheta, dpsi); velocity loops a backward difference of the measured velocity
//   through a first-order low-pass of time constant derivative_filter_tau (exact ZOH
//   discretisation: d(k) = d(k-1) + a (raw - d(k-1)), a = 1 - exp(-Ts/tau)).
// Anti-windup by conditional integration: the integrator holds while the output would be
// saturated and the error would push it further into the limit.
// Non-finite inputs of a loop are refused: previous output returned, loop state untouched.
//
// Header-only, standard library only, no allocation, no exceptions, no virtual calls.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "attributes.hpp"
#include "cascade_limits.hpp"
#include "loops.hpp"
#include "measurement.hpp"
#include "tilt_to_attitude.hpp"

namespace ladrc::control {

template <class T>
struct PidGains {
  T kp;  // proportional [output unit per input unit]
  T ki;  // integral [output unit per input unit per s]
  T kd;  // derivative [output unit per input unit per 1/s]
};

template <class T>
struct PidCascadeConfig {
  std::array<PidGains<T>, kLoopCount> gains{};  // indexed by loop_index(Loop)
  CascadeLimits<T> limits{};
  T sample_time{};   // Ts [s]
  T hover_thrust{};  // m g of the nominal model [N]: the vz loop's output offset
  // Velocity loops' derivative low-pass time constant [s]; unset: 5 sample_time.
  std::optional<T> derivative_filter_tau{};
};

// One PID loop's memory.
template <class T>
struct PidLoopState {
  T integral{};          // I [output unit]
  T prev_measurement{};  // last accepted measurement (velocity loops' difference)
  T derivative{};        // filtered dy/dt (velocity loops)
  T u_prev{};            // last output, clamped
};

template <class T>
class PidCascade {
 public:
  struct State {
    std::array<PidLoopState<T>, kLoopCount> loops{};  // indexed by loop_index(Loop)
  };

  // All or nothing: false (previous configuration kept) when a gain is non-finite or < 0,
  // sample_time or derivative_filter_tau is non-finite or <= 0, a limit is invalid, or
  // hover_thrust is outside [0, thrust_max].
  LADRC_NODISCARD("on false the previous configuration (or none) stays in force: refuse to fly")
  bool configure(const PidCascadeConfig<T>& config) {
    if (!(std::isfinite(config.sample_time) && config.sample_time > T(0))) return false;
    if (!config.limits.valid()) return false;
    if (!(std::isfinite(config.hover_thrust) && config.hover_thrust >= T(0) &&
          config.hover_thrust <= config.limits.thrust_max)) {
      return false;
    }
    for (const PidGains<T>& g : config.gains) {
      for (const T v : {g.kp, g.ki, g.kd}) {
        if (!(std::isfinite(v) && v >= T(0))) return false;
      }
    }
    const T tau = config.derivative_filter_tau.value_or(T(5) * config.sample_time);
    if (!(std::isfinite(tau) && tau > T(0))) return false;

    const CascadeLimits<T>& lim = config.limits;
    std::array<Bounds, kLoopCount> bounds{};
    const auto set = [&](Loop l, T lo, T hi, T offset) { bounds[loop_index(l)] = {lo, hi, offset}; };
    set(Loop::kX, -lim.horizontal_speed_max, lim.horizontal_speed_max, T(0));
    set(Loop::kY, -lim.horizontal_speed_max, lim.horizontal_speed_max, T(0));
    set(Loop::kZ, -lim.vertical_speed_max, lim.vertical_speed_max, T(0));
    set(Loop::kVx, -lim.tilt_max, lim.tilt_max, T(0));
    set(Loop::kVy, -lim.tilt_max, lim.tilt_max, T(0));
    set(Loop::kVz, T(0), lim.thrust_max, config.hover_thrust);
    set(Loop::kTheta, -lim.pitch_torque_max, lim.pitch_torque_max, T(0));
    set(Loop::kPhi, -lim.roll_torque_max, lim.roll_torque_max, T(0));
    set(Loop::kPsi, -lim.yaw_torque_max, lim.yaw_torque_max, T(0));

    config_ = config;
    bounds_ = bounds;
    filter_alpha_ = T(1) - std::exp(-config.sample_time / tau);
    configured_ = true;
    return true;
  }

  bool configured() const { return configured_; }
  const PidCascadeConfig<T>& config() const { return config_; }

  // Hover at y0: integrators empty, velocity differences primed with the measured velocities
  // (no derivative kick on the first period), outputs at their equilibrium (hover_thrust for
  // vz, 0 elsewhere).
  State initial_state(const Measurement<T>& y0) const noexcept {
    // What each loop measures, in Loop order.
    const std::array<T, kLoopCount> measured = {y0.x, y0.y, y0.z, y0.dx, y0.dy, y0.dz, y0.theta, y0.phi, y0.psi};
    State s;
    for (const Loop l : kAllLoops) {
      PidLoopState<T>& ls = s.loops[loop_index(l)];
      ls.u_prev = bounds_[loop_index(l)].offset;
      ls.prev_measurement = measured[loop_index(l)];
    }
    return s;
  }

  // One control period; same wiring as LadrcCascade::step. In attitude mode vx_ref, vy_ref,
  // ux, uy are reported as 0 and the x, y, vx, vy loops are not stepped.
  CascadeCommand<T> step(State& s, const Measurement<T>& y, const Setpoint<T>& r) const noexcept {
    CascadeCommand<T> cmd{};
    if (r.attitude_mode) {
      cmd.theta_ref = r.theta;
      cmd.phi_ref = r.phi;
    } else {
      cmd.vx_ref = rate_fed(s, Loop::kX, y.x, r.x, y.dx);
      cmd.vy_ref = rate_fed(s, Loop::kY, y.y, r.y, y.dy);
      cmd.ux = differenced(s, Loop::kVx, y.dx, cmd.vx_ref);
      cmd.uy = differenced(s, Loop::kVy, y.dy, cmd.vy_ref);
      // Without a yaw measurement keep rotating by psi's last accepted measurement.
      const T psi = std::isfinite(y.psi) ? y.psi : s.loops[loop_index(Loop::kPsi)].prev_measurement;
      const AttitudeSetpoint<T> a = tilt_to_attitude(cmd.ux, cmd.uy, psi);
      cmd.theta_ref = a.theta;
      cmd.phi_ref = a.phi;
    }
    cmd.vz_ref = rate_fed(s, Loop::kZ, y.z, r.z, y.dz);
    cmd.U[0] = differenced(s, Loop::kVz, y.dz, cmd.vz_ref);
    cmd.U[1] = rate_fed(s, Loop::kPhi, y.phi, cmd.phi_ref, y.dphi);
    cmd.U[2] = rate_fed(s, Loop::kTheta, y.theta, cmd.theta_ref, y.dtheta);
    cmd.U[3] = rate_fed(s, Loop::kPsi, y.psi, r.psi, y.dpsi);
    return cmd;
  }

 private:
  struct Bounds {
    T lo, hi, offset;
  };

  // A loop whose derivative is measured directly (position and angle loops).
  T rate_fed(State& s, Loop l, T y, T r, T rate) const {
    PidLoopState<T>& ls = s.loops[loop_index(l)];
    if (!configured_ || !std::isfinite(y) || !std::isfinite(r) || !std::isfinite(rate)) {
      return ls.u_prev;
    }
    ls.prev_measurement = y;
    return pid(ls, l, r - y, rate);
  }

  // A velocity loop: derivative from the low-passed backward difference of y.
  T differenced(State& s, Loop l, T y, T r) const {
    PidLoopState<T>& ls = s.loops[loop_index(l)];
    if (!configured_ || !std::isfinite(y) || !std::isfinite(r)) return ls.u_prev;
    const T raw = (y - ls.prev_measurement) / config_.sample_time;
    ls.derivative += filter_alpha_ * (raw - ls.derivative);
    ls.prev_measurement = y;
    return pid(ls, l, r - y, ls.derivative);
  }

  T pid(PidLoopState<T>& ls, Loop l, T error, T rate) const {
    const PidGains<T>& g = config_.gains[loop_index(l)];
    const Bounds& b = bounds_[loop_index(l)];
    const T fixed = b.offset + g.kp * error - g.kd * rate;
    const T increment = g.ki * config_.sample_time * error;
    const T trial = fixed + ls.integral + increment;
    // Conditional integration: skip the increment if it deepens a saturation.
    const bool deepens = (trial > b.hi && increment > T(0)) || (trial < b.lo && increment < T(0));
    if (!deepens) ls.integral += increment;
    const T u = std::clamp(fixed + ls.integral, b.lo, b.hi);
    ls.u_prev = u;
    return u;
  }

  PidCascadeConfig<T> config_{};
  std::array<Bounds, kLoopCount> bounds_{};
  T filter_alpha_{};
  bool configured_ = false;
};

}  // namespace ladrc::control
