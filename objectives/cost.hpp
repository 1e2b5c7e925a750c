#pragma once
// The scalar an optimiser minimises for one rollout: a weighted integral criterion over the
// tracked channels plus optional penalties. A diverged rollout costs a finite penalty that
// grows the earlier it diverged, so the optimiser always sees an ordered, finite value.

#include <array>
#include <string>
#include <vector>

#include "control/enum_names.hpp"
#include "simulation/rollout_metrics.hpp"

namespace ladrc::objectives {

enum class Criterion : int { kItae = 0, kIae, kIse, kItse };
// Job files and gains.json spell the criterion so ("criterion": "itae").
inline constexpr control::EnumNames<Criterion, 4> kCriterionNames{
    {{Criterion::kItae, "itae"}, {Criterion::kIae, "iae"}, {Criterion::kIse, "ise"}, {Criterion::kItse, "itse"}}};
static_assert(control::lists_in_enumerator_order(kCriterionNames), "one name per criterion, in enumerator order");
constexpr const char* criterion_name(Criterion c) { return control::name_of(kCriterionNames, c); }

struct CostSpec {
  Criterion criterion = Criterion::kItae;  // the paper scores with ITAE
  // Weight per channel (x, y, z, psi, phi, theta); only tracked channels count.
  std::array<double, simulation::kChannelCount> weights{1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  double overshoot_weight = 0.0;   // per percent of the worst overshoot, summed over channels
  double settling_weight = 0.0;    // per second of the worst settling time (unsettled: flown time)
  double effort_weight = 0.0;      // per unit of RolloutMetrics::effort
  double saturation_weight = 0.0;  // per unit of saturation fraction
  // Per unit of rotor_rate_rms / w_hover: the typical period-to-period change of the rotor
  // speeds as a fraction of hover speed, the scale effort uses too, so that one weight means
  // the same on any airframe. RMS rather than the largest step: every period's change moves
  // the cost, which an optimiser can follow; a single worst step moves it only there.
  double smoothness_weight = 0.0;
  // The command axes (thrust, roll, pitch, yaw) whose part of the rotor-speed change
  // smoothness_weight scores: sqrt(sum over these of rotor_rate_rms_by_axis^2), which is
  // rotor_rate_rms itself when all four count (the default). A stage that tunes one axis's
  // loops scores that axis alone, so that the jitter the other stages' loops put on the rotors
  // neither pulls at its gains nor moves its cost when those stages change afterwards.
  std::array<bool, 4> smoothness_axes{true, true, true, true};
  // Per rad s of tilt_excess, the attitude flown beyond the cascade's tilt command limit.
  double tilt_weight = 0.0;
  // Cost of a rollout that diverged at t_d of T: penalty * (2 - t_d / T), in [penalty,
  // 2 penalty]. It must exceed any flown cost; 1e6 is far above ITAE of a flight that holds.
  double divergence_penalty = 1e6;

  std::vector<std::string> validate() const;
};

double rollout_cost(const CostSpec& spec, const simulation::RolloutMetrics& metrics);
// The rotor-speed change [rad/s] smoothness_weight scores: rotor_rate_rms over the axes counted.
double scored_rotor_rate(const CostSpec& spec, const simulation::RolloutMetrics& metrics);

}  // namespace ladrc::objectives
