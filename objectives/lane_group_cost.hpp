#pragma once
// The costs of up to kRolloutLanes candidates on one prepared scenario, flown together in
// lanes when enough of them fill a group (simulation/batched_rollout.hpp) and one by one
// otherwise; the costs are the same either way, so grouping never changes a result.

#include <span>

#include "control/eso.hpp"
#include "objectives/controller_setup.hpp"
#include "objectives/cost.hpp"
#include "simulation/prepared_scenario.hpp"

namespace ladrc::objectives {

// The cost of one gain set flown over p, one rollout: what lane_group_costs gives each lane.
// Throws std::invalid_argument (from make_ladrc_cascade) for a gain that is not positive and
// finite.
double flight_cost(const simulation::PreparedScenario& p, const LadrcGainSet& gains, control::EsoDiscretisation eso,
                   const CostSpec& cost);

// The cost of each gain set flown over p (gains.size() <= simulation::kRolloutLanes,
// out.size() >= gains.size()): in lanes when at least simulation::kMinLanesFilled are given
// and lanes_support holds, else one by one with fly(). Throws std::invalid_argument (from
// make_ladrc_cascade) for a gain that is not positive and finite.
void lane_group_costs(const simulation::PreparedScenario& p, std::span<const LadrcGainSet* const> gains,
                      control::EsoDiscretisation eso, const CostSpec& cost, std::span<double> out);

}  // namespace ladrc::objectives
