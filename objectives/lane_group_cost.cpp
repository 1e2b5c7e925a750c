#include "objectives/lane_group_cost.hpp"

#include "simulation/batched_rollout.hpp"
#include "simulation/closed_loop.hpp"

namespace ladrc::objectives {

double flight_cost(const simulation::PreparedScenario& p, const LadrcGainSet& gains, control::EsoDiscretisation eso,
                   const CostSpec& cost) {
  return rollout_cost(cost, simulation::fly(p, make_ladrc_cascade(p.nominal, gains, eso)));
}

void lane_group_costs(const simulation::PreparedScenario& p, std::span<const LadrcGainSet* const> gains,
                      control::EsoDiscretisation eso, const CostSpec& cost, std::span<double> out) {
  constexpr int kLanes = simulation::kRolloutLanes;
  const std::size_t n = gains.size();
  control::LadrcCascade<double> cascades[kLanes];
  for (std::size_t i = 0; i < n; ++i) cascades[i] = make_ladrc_cascade(p.nominal, *gains[i], eso);
  bool lanes = n >= static_cast<std::size_t>(simulation::kMinLanesFilled);
  for (std::size_t i = 0; i < n && lanes; ++i) lanes = simulation::lanes_support(p, cascades[i]);
  if (lanes) {
    simulation::RolloutMetrics metrics[kLanes];
    simulation::fly_lanes(p, std::span<const control::LadrcCascade<double>>(cascades, n), metrics);
    for (std::size_t i = 0; i < n; ++i) out[i] = rollout_cost(cost, metrics[i]);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = rollout_cost(cost, simulation::fly(p, cascades[i]));
}

}  // namespace ladrc::objectives
