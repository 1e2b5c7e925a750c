#pragma once
// The 12-state rigid-body model of DESIGN.md section 2 (paper (2.2) with the z-up
// correction), integrated by classic RK4 with rotor speeds held over each control period.
//
//   ddphi   = a1 dtheta dpsi + a2 Omega_r dtheta + b1 U2 + W1
//   ddtheta = a3 dphi dpsi   - a4 Omega_r dphi   + b2 U3 + W2
//   ddpsi   = a5 dphi dtheta                     + b3 U4 + W3
//   ddx = (cos phi sin theta cos psi + sin phi sin psi) U1/m + W4
//   ddy = (cos phi sin theta sin psi - sin phi cos psi) U1/m + W5
//   ddz =  cos phi cos theta U1/m - g + W6
//
// with a1 = (Jy-Jz)/Jx, a3 = (Jz-Jx)/Jy, a5 = (Jx-Jy)/Jz, a2 = Jrz/Jx, a4 = Jrz/Jy,
// b_i = 1/J, Omega_r = w1 - w2 + w3 - w4 and U = P_A diag(alpha) w^2 (2.4), (3.6).
//
// Motors (docs/model.md, "Motors and delay"): with motor_time_constant tau = 0 the rotors
// turn at the commanded speeds w held over the period (step()). With tau > 0 the actual
// speeds wa are four more integrated states (step_lagged()),
//   dwa_i/dt = clamp((w_i - wa_i) / tau, -a, a)      (a = rotor_accel_max; no clamp when 0)
// and U and Omega_r above are computed from wa at every RK4 stage.
//
// The derivative, the hold and RK4 are templates over the value type: double for one
// rollout (StateVector), and the simulator's lanes (simulation/lanes.hpp, one value per
// rollout of a group) for many, so that a lane's state equals the scalar step's bit for bit
// (tests/batched_rollout_test.cpp). sin and cos are control/sin_cos.hpp's (within 1.5 units
// in the last place of the exact values), not the C library's: they inline and vectorise.

#include <array>
#include <type_traits>

#include "control/mixer.hpp"
#include "control/sin_cos.hpp"
#include "plant/disturbance.hpp"
#include "plant/quadrotor_params.hpp"
#include "plant/state.hpp"

namespace ladrc::plant {

// What stays constant over one control period under the zero-order hold, per value type T.
template <class T>
struct HeldInputsOf {
  std::array<T, 4> commands{};  // U1 [N], U2..U4 [N m], after faults
  T residual_rotor_speed{};     // Omega_r [rad/s]
};
using HeldInputs = HeldInputsOf<double>;

// The instants at which substep i of a period from t (dt in `steps` RK4 steps) evaluates the
// disturbance W: RK4's stage times t0 (k1), t0 + h/2 (k2, k3) and t0 + h (k4), h = dt/steps.
struct StageTimes {
  double start, mid, end;
};
inline StageTimes stage_times(double t, double dt, int steps, int i) {
  const double h = dt / steps;
  const double t0 = t + i * h;
  return {t0, t0 + 0.5 * h, t0 + h};
}

class QuadrotorPlant {
 public:
  explicit QuadrotorPlant(const QuadrotorParams& nominal, const PlantVariation& variation = {});

  // Rotor speeds w [rad/s] and effectiveness alpha to the held commands (2.4), (3.6).
  HeldInputs hold(const RotorVector& rotor_speeds, const RotorVector& effectiveness) const {
    return hold(std::array<double, 4>{rotor_speeds[0], rotor_speeds[1], rotor_speeds[2], rotor_speeds[3]},
                effectiveness);
  }
  template <class T>
  HeldInputsOf<T> hold(const std::array<T, 4>& w, const RotorVector& effectiveness) const;

  // The state derivative at x under held inputs u and disturbance w. X is StateVector, or any
  // array of kStateSize values with element-wise arithmetic (an Eigen expression such as
  // StateVector::Zero() takes the StateVector overload).
  StateVector derivative(const StateVector& x, const HeldInputs& u, const ForceVector& w) const {
    return derivative<StateVector, double>(x, u, w);
  }
  template <class X, class T,
            std::enable_if_t<!std::is_base_of_v<Eigen::EigenBase<X>, X> || std::is_same_v<X, StateVector>, int> = 0>
  X derivative(const X& x, const HeldInputsOf<T>& u, const ForceVector& w) const;

  // Advances x from t over one control period Ts (params.substeps RK4 steps). W is
  // evaluated at each RK4 stage time; an empty disturbance list costs nothing.
  template <class X, class T>
  void step(X& x, double t, const HeldInputsOf<T>& u, const Disturbances& disturbances) const {
    integrate(x, t, true_params_.sample_time, true_params_.substeps, u, disturbances);
  }

  // Advances x from t by dt in `steps` RK4 steps; step() is this with dt = Ts.
  template <class X, class T>
  void integrate(X& x, double t, double dt, int steps, const HeldInputsOf<T>& u,
                 const Disturbances& disturbances) const;

  // True when the rotors lag their commands (motor_time_constant > 0): a flight then
  // advances with step_lagged(), never step().
  bool motors_lag() const { return true_params_.motor_time_constant > 0.0; }
  // The actual rotor speed of every rotor at t = 0 [rad/s]: the true plant's hover speed
  // clamped to [w_min, w_max], so that a flight from rest starts in equilibrium as without lag.
  double initial_rotor_speed() const { return initial_rotor_speed_; }

  // dwa/dt [rad/s^2] of rotors at actual speeds wa under commands w (the motor law above).
  template <class T>
  std::array<T, 4> rotor_acceleration(const std::array<T, 4>& w, const std::array<T, 4>& wa) const;

  // Advances the rigid body x and the actual rotor speeds wa from t over one control period
  // (params.substeps RK4 steps of the 16 states), with commanded speeds w and effectiveness
  // alpha held. W is evaluated at each RK4 stage time, as in step().
  template <class X, class T>
  void step_lagged(X& x, std::array<T, 4>& wa, double t, const std::array<T, 4>& w, const RotorVector& alpha,
                   const Disturbances& disturbances) const {
    integrate_lagged(x, wa, t, true_params_.sample_time, true_params_.substeps, w, alpha, disturbances);
  }
  template <class X, class T>
  void integrate_lagged(X& x, std::array<T, 4>& wa, double t, double dt, int steps, const std::array<T, 4>& w,
                        const RotorVector& alpha, const Disturbances& disturbances) const;

  const QuadrotorParams& params() const { return true_params_; }

 private:
  QuadrotorParams true_params_;           // nominal parameters with the variation applied
  control::MixerGeometry<double> mixer_;  // of the true airframe
  double a1_, a2_, a3_, a4_, a5_, b1_, b2_, b3_, inverse_mass_;
  double initial_rotor_speed_;
};

template <class T>
HeldInputsOf<T> QuadrotorPlant::hold(const std::array<T, 4>& w, const RotorVector& effectiveness) const {
  std::array<T, 4> squares;
  for (int i = 0; i < 4; ++i) squares[i] = effectiveness[i] * (w[i] * w[i]);
  return {control::mix(mixer_, squares), w[0] - w[1] + w[2] - w[3]};
}

template <class X, class T,
          std::enable_if_t<!std::is_base_of_v<Eigen::EigenBase<X>, X> || std::is_same_v<X, StateVector>, int>>
X QuadrotorPlant::derivative(const X& x, const HeldInputsOf<T>& u, const ForceVector& w) const {
  using control::sin_cos_of;
  const auto [phi, theta, psi] = sin_cos_of(x[kPhi], x[kTheta], x[kPsi]);
  const T& sphi = phi.sin;
  const T& cphi = phi.cos;
  const T& stheta = theta.sin;
  const T& ctheta = theta.cos;
  const T& spsi = psi.sin;
  const T& cpsi = psi.cos;
  const T& omega_r = u.residual_rotor_speed;
  const T thrust_accel = u.commands[0] * inverse_mass_;  // U1/m [m/s^2]
  X dx;
  dx[kPhi] = x[kDphi];
  dx[kDphi] = a1_ * x[kDtheta] * x[kDpsi] + a2_ * omega_r * x[kDtheta] + b1_ * u.commands[1] + w[0];
  dx[kTheta] = x[kDtheta];
  dx[kDtheta] = a3_ * x[kDphi] * x[kDpsi] - a4_ * omega_r * x[kDphi] + b2_ * u.commands[2] + w[1];
  dx[kPsi] = x[kDpsi];
  dx[kDpsi] = a5_ * x[kDphi] * x[kDtheta] + b3_ * u.commands[3] + w[2];
  dx[kX] = x[kDx];
  dx[kDx] = (cphi * stheta * cpsi + sphi * spsi) * thrust_accel + w[3];
  dx[kY] = x[kDy];
  dx[kDy] = (cphi * stheta * spsi - sphi * cpsi) * thrust_accel + w[4];
  dx[kZ] = x[kDz];
  dx[kDz] = cphi * ctheta * thrust_accel - true_params_.gravity + w[5];
  return dx;
}

template <class T>
std::array<T, 4> QuadrotorPlant::rotor_acceleration(const std::array<T, 4>& w, const std::array<T, 4>& wa) const {
  using control::clamp;
  const double tau = true_params_.motor_time_constant;
  const double a = true_params_.rotor_accel_max;
  std::array<T, 4> dwa;
  for (int i = 0; i < 4; ++i) {
    dwa[i] = (w[i] - wa[i]) / tau;
    if (a > 0.0) dwa[i] = clamp(dwa[i], T(-a), T(a));
  }
  return dwa;
}

template <class X, class T>
void QuadrotorPlant::integrate_lagged(X& x, std::array<T, 4>& wa, double t, double dt, int steps,
                                      const std::array<T, 4>& w, const RotorVector& alpha,
                                      const Disturbances& disturbances) const {
  const double h = dt / steps;
  const bool disturbed = !disturbances.empty();
  const ForceVector none = ForceVector::Zero();
  const auto advance = [&x](double step, const X& slope) {
    X to;
#pragma GCC unroll 1
    for (int s = 0; s < kStateSize; ++s) to[s] = x[s] + step * slope[s];
    return to;
  };
  const auto advance_rotors = [&wa](double step, const std::array<T, 4>& slope) {
    std::array<T, 4> to;
    for (int r = 0; r < 4; ++r) to[r] = wa[r] + step * slope[r];
    return to;
  };
  for (int i = 0; i < steps; ++i) {
    const StageTimes at = stage_times(t, dt, steps, i);
    const ForceVector w0 = disturbed ? disturbances.evaluate(at.start) : none;
    const ForceVector w_mid = disturbed ? disturbances.evaluate(at.mid) : none;
    const ForceVector w1 = disturbed ? disturbances.evaluate(at.end) : none;
    // Each stage: the rigid body under the thrusts of the stage's actual rotor speeds.
    const X k1 = derivative(x, hold(wa, alpha), w0);
    const std::array<T, 4> r1 = rotor_acceleration(w, wa);
    const std::array<T, 4> wa2 = advance_rotors(0.5 * h, r1);
    const X k2 = derivative(advance(0.5 * h, k1), hold(wa2, alpha), w_mid);
    const std::array<T, 4> r2 = rotor_acceleration(w, wa2);
    const std::array<T, 4> wa3 = advance_rotors(0.5 * h, r2);
    const X k3 = derivative(advance(0.5 * h, k2), hold(wa3, alpha), w_mid);
    const std::array<T, 4> r3 = rotor_acceleration(w, wa3);
    const std::array<T, 4> wa4 = advance_rotors(h, r3);
    const X k4 = derivative(advance(h, k3), hold(wa4, alpha), w1);
    const std::array<T, 4> r4 = rotor_acceleration(w, wa4);
    const double sixth = h / 6.0;
#pragma GCC unroll 1
    for (int s = 0; s < kStateSize; ++s) x[s] += sixth * (k1[s] + 2.0 * k2[s] + 2.0 * k3[s] + k4[s]);
    for (int r = 0; r < 4; ++r) wa[r] += sixth * (r1[r] + 2.0 * r2[r] + 2.0 * r3[r] + r4[r]);
  }
}

template <class X, class T>
void QuadrotorPlant::integrate(X& x, double t, double dt, int steps, const HeldInputsOf<T>& u,
                               const Disturbances& disturbances) const {
  const double h = dt / steps;
  const bool disturbed = !disturbances.empty();
  const ForceVector none = ForceVector::Zero();
  // x + step * slope, coefficient by coefficient. The two loops over the states stay loops
  // (unroll 1): fully unrolled for lanes they were 4.7 kB of the lane period's code, which then
  // no longer fit the instruction cache (docs/benchmarks.md, issue 15); for double the compiler
  // still vectorises them.
  const auto advance = [&x](double step, const X& slope) {
    X to;
#pragma GCC unroll 1
    for (int s = 0; s < kStateSize; ++s) to[s] = x[s] + step * slope[s];
    return to;
  };
  for (int i = 0; i < steps; ++i) {
    const StageTimes at = stage_times(t, dt, steps, i);
    const ForceVector w0 = disturbed ? disturbances.evaluate(at.start) : none;
    const ForceVector w_mid = disturbed ? disturbances.evaluate(at.mid) : none;
    const ForceVector w1 = disturbed ? disturbances.evaluate(at.end) : none;
    const X k1 = derivative(x, u, w0);
    const X k2 = derivative(advance(0.5 * h, k1), u, w_mid);
    const X k3 = derivative(advance(0.5 * h, k2), u, w_mid);
    const X k4 = derivative(advance(h, k3), u, w1);
    const double sixth = h / 6.0;
#pragma GCC unroll 1
    for (int s = 0; s < kStateSize; ++s) x[s] += sixth * (k1[s] + 2.0 * k2[s] + 2.0 * k3[s] + k4[s]);
  }
}

}  // namespace ladrc::plant
