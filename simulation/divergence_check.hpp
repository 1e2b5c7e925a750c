#pragma once
// The divergence guard of a rollout: cheap checks on the true state after each period, once
// for one state (plant::StateVector, the scalar loop) and for lanes of states (the lane
// flight), where each rule gives a mask instead of a branch.

#include <array>
#include <type_traits>

#include "control/measurement.hpp"
#include "control/scalar_ops.hpp"
#include "plant/state.hpp"
#include "simulation/rollout_metrics.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::simulation {

// Which rules of the guard a state breaks (per lane, for a lane state).
template <class M>
struct DivergenceFlags {
  M non_finite, tilt, ground_impact, runaway, spin;

  M any() const { return non_finite | tilt | ground_impact | runaway | spin; }
};

// The reason the scalar guard reports: the first rule broken, in the order above.
inline DivergenceReason first_reason(bool non_finite, bool tilt, bool ground_impact, bool runaway, bool spin) {
  if (non_finite) return DivergenceReason::kNonFinite;
  if (tilt) return DivergenceReason::kTilt;
  if (ground_impact) return DivergenceReason::kGroundImpact;
  if (runaway) return DivergenceReason::kRunaway;
  if (spin) return DivergenceReason::kSpin;
  return DivergenceReason::kNone;
}

// x: the 12 states (DESIGN.md section 2 order) of any value type. `position_ref` is (x, y,
// z) of the reference; in attitude mode only z is held, so only the altitude error counts
// toward a runaway.
template <class X>
inline auto divergence_flags(const DivergenceGuard& g, const X& x, const double* position_ref, bool attitude_mode) {
  using V = std::decay_t<decltype(x[0])>;
  using control::all_finite;  // or the lane type's, found by argument-dependent lookup
  using std::abs;
  DivergenceFlags<control::MaskOf<V>> f;
  f.non_finite =
      !all_finite(x[plant::kPhi], x[plant::kDphi], x[plant::kTheta], x[plant::kDtheta], x[plant::kPsi], x[plant::kDpsi],
                  x[plant::kX], x[plant::kDx], x[plant::kY], x[plant::kDy], x[plant::kZ], x[plant::kDz]);
  f.tilt = control::any_true(abs(x[plant::kPhi]) > g.max_tilt, abs(x[plant::kTheta]) > g.max_tilt);
  f.ground_impact = x[plant::kZ] < g.ground_z;
  const V ex = attitude_mode ? V(0.0) : V(x[plant::kX] - position_ref[0]);
  const V ey = attitude_mode ? V(0.0) : V(x[plant::kY] - position_ref[1]);
  const V ez = x[plant::kZ] - position_ref[2];
  const double limit = g.max_position_error;
  const V speed2 = x[plant::kDx] * x[plant::kDx] + x[plant::kDy] * x[plant::kDy] + x[plant::kDz] * x[plant::kDz];
  f.runaway = control::any_true(ex * ex + ey * ey + ez * ez > limit * limit, speed2 > g.max_speed * g.max_speed);
  f.spin = control::any_true(abs(x[plant::kDphi]) > g.max_rate, abs(x[plant::kDtheta]) > g.max_rate,
                             abs(x[plant::kDpsi]) > g.max_rate);
  return f;
}

// The commands of a period (cascade outputs and setpoints, and what goes to the mixer) that
// are not finite, per lane. A non-finite command would be clamped into finite rotor speeds
// and flown on, so the flight ends before that period instead (a finite flight never has one,
// so none of its bits changes).
template <class V>
inline control::MaskOf<V> non_finite_command(const control::CascadeCommand<V>& c, const std::array<V, 4>& mixer) {
  using control::all_finite;
  return !all_finite(c.vx_ref, c.vy_ref, c.vz_ref, c.ux, c.uy, c.theta_ref, c.phi_ref, c.U[0], c.U[1], c.U[2], c.U[3],
                     mixer[0], mixer[1], mixer[2], mixer[3]);
}

inline DivergenceReason check_divergence(const DivergenceGuard& g, const plant::StateVector& x,
                                         const double* position_ref, bool attitude_mode) {
  const DivergenceFlags<bool> f = divergence_flags(g, x, position_ref, attitude_mode);
  return first_reason(f.non_finite, f.tilt, f.ground_impact, f.runaway, f.spin);
}

}  // namespace ladrc::simulation
