#pragma once
// The LADRC flight cascade of DESIGN.md section 3 (paper figure 3): nine LADRC loops.
//
//   loop             order  measures        reference        output (clamp)
//   x, y, z          1      position [m]    Setpoint x,y,z   v_ref [m/s] (+-horizontal /
//                                                            +-vertical_speed_max)
//   vx, vy           1      dx, dy [m/s]    vx_ref, vy_ref   tilt u_x, u_y [rad] (+-tilt_max)
//   vz               1      dz [m/s]        vz_ref           U1 [N] ([0, thrust_max])
//   theta, phi, psi  2      angle [rad]     theta_ref,       U3, U2, U4 [N m]
//                                           phi_ref, psi     (+-pitch/roll/yaw_torque_max)
//
// Nominal b0 (the tuner's starting point, not enforced here): 1 for x, y, z; g for vx, vy;
// 1/m for vz; 1/Jy, 1/Jx, 1/Jz for theta, phi, psi. The tilt commands become attitude
// setpoints through the measured yaw (control/tilt_to_attitude.hpp). The yaw reference is
// not wrapped: psi is treated as a continuous angle, as the plant integrates it.
//
// Per period: Measurement y(k) (DESIGN.md section 2 order) and Setpoint r(k) -> commands U(k)
// for the inverse mixer, plus the inner setpoints for traces. Every loop refuses non-finite
// inputs at its door (returns its previous output, keeps its state); a non-finite measured
// yaw falls back to the psi observer's yaw estimate for the rotation. The wiring is
// ladrc_cascade_update, a template over the scalar and the loops' storage, which the
// simulator's lane form instantiates too: one text for the runtime and every rollout.
//
// Header-only, standard library only, no allocation, no exceptions, no virtual calls.

#include <array>
#include <cmath>
#include <type_traits>

#include "attributes.hpp"
#include "cascade_limits.hpp"
#include "ladrc.hpp"
#include "ladrc_gains.hpp"
#include "loops.hpp"
#include "measurement.hpp"
#include "scalar_ops.hpp"
#include "tilt_to_attitude.hpp"

namespace ladrc::control {

template <class T>
struct CascadeConfig {
  std::array<LadrcGains<T>, kLoopCount> gains{};  // indexed by loop_index(Loop)
  CascadeLimits<T> limits{};
  T sample_time{};   // Ts [s], paper Table 1: 0.01
  T hover_thrust{};  // m g of the nominal model [N]: the vz loop's equilibrium input
  EsoDiscretisation discretisation = EsoDiscretisation::kZeroOrderHold;
};

// The cascade's observer states, one per loop: translation[loop_index(l)] for l in x..vz,
// attitude[loop_index(l) - loop_index(Loop::kTheta)] for theta, phi, psi; z[Order] of each
// is that loop's total-disturbance estimate (see LadrcCascade::disturbance_estimate).
template <class T>
struct LadrcCascadeState {
  std::array<EsoState<T, 1>, 6> translation{};  // x, y, z, vx, vy, vz
  std::array<EsoState<T, 2>, 3> attitude{};     // theta, phi, psi
};

// A loop named at compile time, so that a loop storage dispatches on it without a branch.
template <Loop L>
using LoopTag = std::integral_constant<Loop, L>;

// One control period of the cascade's wiring (figure 3), over any value type V and any loop
// storage: step(LoopTag<l>{}, y, r) runs loop l's period (ladrc_update, control/ladrc.hpp)
// and returns its output. yaw_estimate is the psi observer's z1 before the period, the yaw
// used for the rotation when the measured one is not finite. In attitude mode vx_ref, vy_ref,
// ux, uy are reported as 0 and the x, y, vx, vy loops are not stepped.
template <class V, class StepLoop>
CascadeCommand<V> ladrc_cascade_update(const Measurement<V>& y, const Setpoint<V>& r, const V& yaw_estimate,
                                       StepLoop&& step) noexcept {
  // Every field is computed before the command is built whole: a command value-initialised
  // and then overwritten field by field cost a lane type a 700-byte memset each period.
  V vx_ref(0.0), vy_ref(0.0), ux(0.0), uy(0.0), theta_ref, phi_ref;
  if (r.attitude_mode) {
    theta_ref = r.theta;
    phi_ref = r.phi;
  } else {
    vx_ref = step(LoopTag<Loop::kX>{}, y.x, r.x);
    vy_ref = step(LoopTag<Loop::kY>{}, y.y, r.y);
    ux = step(LoopTag<Loop::kVx>{}, y.dx, vx_ref);
    uy = step(LoopTag<Loop::kVy>{}, y.dy, vy_ref);
    const V psi = select(is_finite(y.psi), y.psi, yaw_estimate);
    const AttitudeSetpoint<V> a = tilt_to_attitude(ux, uy, psi);
    theta_ref = a.theta;
    phi_ref = a.phi;
  }
  const V vz_ref = step(LoopTag<Loop::kZ>{}, y.z, r.z);
  const V u1 = step(LoopTag<Loop::kVz>{}, y.dz, vz_ref);
  const V u2 = step(LoopTag<Loop::kPhi>{}, y.phi, phi_ref);
  const V u3 = step(LoopTag<Loop::kTheta>{}, y.theta, theta_ref);
  const V u4 = step(LoopTag<Loop::kPsi>{}, y.psi, r.psi);
  return {{u1, u2, u3, u4}, vx_ref, vy_ref, vz_ref, ux, uy, theta_ref, phi_ref};
}

template <class T>
class LadrcCascade {
 public:
  using FirstOrder = Ladrc<T, 1>;
  using SecondOrder = Ladrc<T, 2>;
  static constexpr int kFirstOrderLoops = 6;   // x, y, z, vx, vy, vz
  static constexpr int kSecondOrderLoops = 3;  // theta, phi, psi

  // Copyable per-loop observer states (LadrcCascadeState above).
  using State = LadrcCascadeState<T>;

  // Configures all nine loops or none: false (previous configuration kept) when a gain,
  // sample_time, a limit or hover_thrust is invalid (hover_thrust must be finite, in
  // [0, thrust_max]).
  LADRC_NODISCARD("on false the previous configuration (or none) stays in force: refuse to fly")
  bool configure(const CascadeConfig<T>& config) {
    const CascadeLimits<T>& lim = config.limits;
    if (!lim.valid()) return false;
    if (!(std::isfinite(config.hover_thrust) && config.hover_thrust >= T(0) && config.hover_thrust <= lim.thrust_max)) {
      return false;
    }
    std::array<FirstOrder, kFirstOrderLoops> first{};
    std::array<SecondOrder, kSecondOrderLoops> second{};
    bool ok = true;
    const auto setup = [&](auto& loop, Loop which, T bound_lo, T bound_hi) {
      ok = ok && loop.configure(config.gains[loop_index(which)], config.sample_time, bound_lo, bound_hi,
                                config.discretisation);
    };
    setup(first[loop_index(Loop::kX)], Loop::kX, -lim.horizontal_speed_max, lim.horizontal_speed_max);
    setup(first[loop_index(Loop::kY)], Loop::kY, -lim.horizontal_speed_max, lim.horizontal_speed_max);
    setup(first[loop_index(Loop::kZ)], Loop::kZ, -lim.vertical_speed_max, lim.vertical_speed_max);
    setup(first[loop_index(Loop::kVx)], Loop::kVx, -lim.tilt_max, lim.tilt_max);
    setup(first[loop_index(Loop::kVy)], Loop::kVy, -lim.tilt_max, lim.tilt_max);
    setup(first[loop_index(Loop::kVz)], Loop::kVz, T(0), lim.thrust_max);
    setup(second[attitude_slot(Loop::kTheta)], Loop::kTheta, -lim.pitch_torque_max, lim.pitch_torque_max);
    setup(second[attitude_slot(Loop::kPhi)], Loop::kPhi, -lim.roll_torque_max, lim.roll_torque_max);
    setup(second[attitude_slot(Loop::kPsi)], Loop::kPsi, -lim.yaw_torque_max, lim.yaw_torque_max);
    if (!ok) return false;
    first_ = first;
    second_ = second;
    config_ = config;
    configured_ = true;
    return true;
  }

  bool configured() const { return configured_; }
  const CascadeConfig<T>& config() const { return config_; }

  // Observers consistent with hover at y0: position loops z1 = position; velocity loops
  // z1 = velocity; vz's equilibrium input is hover_thrust (disturbance estimate -b0 m g);
  // angle loops z1 = angle, z2 = measured rate. All other equilibrium inputs are zero.
  State initial_state(const Measurement<T>& y0) const noexcept {
    State s;
    const auto tr = [&](Loop l, T measured, T u_eq) {
      s.translation[loop_index(l)] = first_[loop_index(l)].initial_state(measured, T(0), u_eq);
    };
    tr(Loop::kX, y0.x, T(0));
    tr(Loop::kY, y0.y, T(0));
    tr(Loop::kZ, y0.z, T(0));
    tr(Loop::kVx, y0.dx, T(0));
    tr(Loop::kVy, y0.dy, T(0));
    tr(Loop::kVz, y0.dz, config_.hover_thrust);
    const auto att = [&](Loop l, T angle, T rate) {
      s.attitude[attitude_slot(l)] = second_[attitude_slot(l)].initial_state(angle, rate, T(0));
    };
    att(Loop::kTheta, y0.theta, y0.dtheta);
    att(Loop::kPhi, y0.phi, y0.dphi);
    att(Loop::kPsi, y0.psi, y0.dpsi);
    return s;
  }

  // One control period (ladrc_cascade_update above, on this cascade's loops).
  CascadeCommand<T> step(State& s, const Measurement<T>& y, const Setpoint<T>& r) const noexcept {
    return ladrc_cascade_update(y, r, s.attitude[attitude_slot(Loop::kPsi)].z[0], [&](auto loop, T yl, T rl) {
      constexpr Loop l = decltype(loop)::value;
      if constexpr (loop_order(l) == 1) {
        return first_[loop_index(l)].step(s.translation[loop_index(l)], yl, rl);
      } else {
        return second_[attitude_slot(l)].step(s.attitude[attitude_slot(l)], yl, rl);
      }
    });
  }

  // The loop's total-disturbance estimate z_{n+1} [units of y^(n)]; e.g. psi's is the yaw
  // disturbance of paper figure 9(c) minus the b0 U4 it balances.
  static T disturbance_estimate(const State& s, Loop l) {
    if (loop_order(l) == 1) return s.translation[loop_index(l)].z[1];
    return s.attitude[attitude_slot(l)].z[2];
  }

  // The loop's last output (clamped), i.e. the u the observer saw.
  static T last_output(const State& s, Loop l) {
    if (loop_order(l) == 1) return s.translation[loop_index(l)].u_prev;
    return s.attitude[attitude_slot(l)].u_prev;
  }

  const FirstOrder& loop1(Loop l) const { return first_[loop_index(l)]; }
  const SecondOrder& loop2(Loop l) const { return second_[attitude_slot(l)]; }

  static constexpr int attitude_slot(Loop l) { return loop_index(l) - loop_index(Loop::kTheta); }

 private:
  std::array<FirstOrder, kFirstOrderLoops> first_{};
  std::array<SecondOrder, kSecondOrderLoops> second_{};
  CascadeConfig<T> config_{};
  bool configured_ = false;
};

}  // namespace ladrc::control
