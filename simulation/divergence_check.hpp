#pragma once
// The divergence guard of a rollout: cheap checks on the true state after each period.

#include <cmath>

#include "plant/state.hpp"
#include "simulation/rollout_metrics.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::simulation {

// `position_ref` is (x, y, z) of the reference; in attitude mode only z is held, so only
// the altitude error counts toward a runaway.
inline DivergenceReason check_divergence(const DivergenceGuard& g, const plant::StateVector& x,
                                         const double* position_ref, bool attitude_mode) {
  if (!x.allFinite()) return DivergenceReason::kNonFinite;
  if (std::abs(x[plant::kPhi]) > g.max_tilt || std::abs(x[plant::kTheta]) > g.max_tilt) return DivergenceReason::kTilt;
  if (x[plant::kZ] < g.ground_z) return DivergenceReason::kGroundImpact;
  const double ex = attitude_mode ? 0.0 : x[plant::kX] - position_ref[0];
  const double ey = attitude_mode ? 0.0 : x[plant::kY] - position_ref[1];
  const double ez = x[plant::kZ] - position_ref[2];
  const double limit = g.max_position_error;
  if (ex * ex + ey * ey + ez * ez > limit * limit) return DivergenceReason::kRunaway;
  const double speed2 = x[plant::kDx] * x[plant::kDx] + x[plant::kDy] * x[plant::kDy] + x[plant::kDz] * x[plant::kDz];
  if (speed2 > g.max_speed * g.max_speed) return DivergenceReason::kRunaway;
  if (std::abs(x[plant::kDphi]) > g.max_rate || std::abs(x[plant::kDtheta]) > g.max_rate ||
      std::abs(x[plant::kDpsi]) > g.max_rate)
    return DivergenceReason::kSpin;
  return DivergenceReason::kNone;
}

}  // namespace ladrc::simulation
