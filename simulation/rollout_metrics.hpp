#pragma once
// What one closed-loop flight measured: integral error criteria and step-response figures
// per reference channel, effort, saturation, and how (and when) it diverged if it did.

#include <array>
#include <cmath>
#include <limits>

#include "control/enum_names.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::simulation {

enum class CommandAxis : int { kThrust = 0, kRoll, kPitch, kYaw };
inline constexpr control::EnumNames<CommandAxis, 4> kCommandAxisNames{{{CommandAxis::kThrust, "thrust"},
                                                                       {CommandAxis::kRoll, "roll"},
                                                                       {CommandAxis::kPitch, "pitch"},
                                                                       {CommandAxis::kYaw, "yaw"}}};
static_assert(control::lists_in_enumerator_order(kCommandAxisNames), "one name per axis, in enumerator order");

enum class DivergenceReason : int { kNone = 0, kNonFinite, kTilt, kGroundImpact, kRunaway, kSpin };
// Metrics files and the simulate report spell the reason so ("divergence_reason": "tilt_limit").
inline constexpr control::EnumNames<DivergenceReason, 6> kDivergenceReasonNames{
    {{DivergenceReason::kNone, "none"},
     {DivergenceReason::kNonFinite, "non_finite_state"},
     {DivergenceReason::kTilt, "tilt_limit"},
     {DivergenceReason::kGroundImpact, "ground_impact"},
     {DivergenceReason::kRunaway, "runaway"},
     {DivergenceReason::kSpin, "spin"}}};
static_assert(control::lists_in_enumerator_order(kDivergenceReasonNames), "one name per reason, in enumerator order");
constexpr const char* divergence_reason_name(DivergenceReason reason) {
  return control::name_of(kDivergenceReasonNames, reason);
}

struct ChannelMetrics {
  bool tracked = false;
  // Integrals over the flown time of the tracking error e = r - y of the true state,
  // sampled once per control period (rectangle rule): IAE = sum |e| Ts,
  // ISE = sum e^2 Ts, ITAE = sum t |e| Ts, ITSE = sum t e^2 Ts.
  double iae = 0.0, ise = 0.0, itae = 0.0, itse = 0.0;
  double max_abs_error = 0.0;
  double rms_error = 0.0;
  // Step-response figures over the channel's level changes; the worst one is kept.
  int step_count = 0;
  double overshoot_percent = 0.0;  // max over steps of the peak beyond the new level / |step|
  double rise_time = std::numeric_limits<double>::quiet_NaN();      // [s], NaN if never risen
  double settling_time = std::numeric_limits<double>::quiet_NaN();  // [s], NaN if never settled
  bool settled = true;                                              // every step settled within its window
};

struct RolloutMetrics {
  std::array<ChannelMetrics, kChannelCount> channels{};
  // Effort: integral of sum_i ((w_i - w_hover) / w_hover)^2 dt [s], dimensionless speeds.
  double effort = 0.0;
  // Fraction of control periods in which at least one rotor command was clamped, i.e. a
  // rotor sat at 0 or at w_max: the clamp (simulation/rotor_allocation.hpp) is the only way a
  // speed reaches either bound, short of a command landing on it exactly.
  double saturation_fraction = 0.0;
  // How hard the rotor commands jump, from the applied (clamped) speeds w_i(k) [rad/s] of
  // periods k = 1 .. steps-1 (period 0 has no predecessor in the flight, so it is skipped
  // rather than compared with an assumed hover speed):
  //   rotor_rate_rms = sqrt(sum_k sum_i (w_i(k) - w_i(k-1))^2 / (4 (steps - 1)))  [rad/s]
  //   max_rotor_step = max_k,i |w_i(k) - w_i(k-1)|                                 [rad/s]
  // Both 0 when fewer than two periods were flown.
  double rotor_rate_rms = 0.0;
  double max_rotor_step = 0.0;
  // rotor_rate_rms split by the command axis that moved the rotors (thrust, roll, pitch, yaw:
  // control::kAxisSigns, the patterns of the inverse mixer). Axis k's part of a period's
  // change is a_k = sum_i kAxisSigns[k][i] (w_i(k) - w_i(k-1)) / 4, the amount by which that
  // axis moved each rotor; its RMS over the same periods is
  //   rotor_rate_rms_by_axis[k] = sqrt(sum_k a_k^2 / (steps - 1))                   [rad/s]
  // and, the patterns being orthogonal, the squares of the four add up to rotor_rate_rms^2.
  // A stage that tunes one axis scores only that axis's part (CostSpec::smoothness_axes),
  // so the jitter the other stages' loops put on the rotors does not move its cost.
  std::array<double, 4> rotor_rate_rms_by_axis{};
  // Attitude of the true state x_k over the flown periods k = 0 .. steps-1 (the state that
  // tripped a divergence guard is final_state, not counted): max |phi|, max |theta| [rad],
  // and the time integral beyond the cascade's tilt command limit L (tilt_limit below), by
  // the rectangle rule like the error integrals:
  //   tilt_excess = sum_k (max(0, |phi_k| - L) + max(0, |theta_k| - L)) Ts   [rad s]
  double max_abs_phi = 0.0;
  double max_abs_theta = 0.0;
  double tilt_excess = 0.0;
  // The scales the figures above were measured against (the controller's nominal model):
  // w_hover [rad/s], which the cost divides rotor_rate_rms by, and L [rad].
  double hover_rotor_speed = 0.0;
  double tilt_limit = 0.0;
  bool diverged = false;
  DivergenceReason reason = DivergenceReason::kNone;
  double divergence_time = std::numeric_limits<double>::quiet_NaN();  // [s]
  double flown_time = 0.0;                                            // [s]
  double duration = 0.0;                                              // [s], what the scenario asked for
  int steps = 0;                                                      // control periods flown
  // The true plant state when the flight ended: after its last period, or the state that
  // tripped the divergence guard.
  std::array<double, plant::kStateSize> final_state{};
};

}  // namespace ladrc::simulation
