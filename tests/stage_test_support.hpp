#pragma once
// A small tuning stage over shipped scenarios, flown by the tests of the stage objective and
// of the regression guard (stage_objective_test.cpp, regression_guard_test.cpp).

#include <string>
#include <utility>
#include <vector>

#include "config/gains_file.hpp"
#include "config/scenario_loader.hpp"
#include "objectives/stage_objective.hpp"
#include "test_support.hpp"

namespace ladrc::testing {

// psi's three gains (b0, w0, wc): what a yaw stage tunes.
inline std::vector<objectives::TunedGain> yaw_gains() {
  std::vector<objectives::TunedGain> tuned;
  for (int f = 0; f < 3; ++f) tuned.push_back({control::Loop::kPsi, static_cast<objectives::GainField>(f)});
  return tuned;
}

// A stage tuning `tuned` away from the hand-picked gains over the shipped scenarios
// `scenario_names` (configs/scenarios/, weight 1 each), with the default cost and ensemble and
// zero-order-hold observers.
inline objectives::StageObjective stage_over(const std::vector<std::string>& scenario_names,
                                             std::vector<objectives::TunedGain> tuned,
                                             const objectives::StageConstraints& constraints, int threads) {
  std::vector<objectives::StageScenario> scenarios;
  for (const std::string& name : scenario_names) {
    const auto loaded = config::load_scenario(source_path("configs/scenarios/" + name + ".json"));
    scenarios.push_back({name, simulation::prepare_scenario(loaded.scenario, loaded.plant), 1.0});
  }
  return objectives::StageObjective(plant::QuadrotorParams{}, config::hand_picked_gains().ladrc, std::move(tuned),
                                    std::move(scenarios), objectives::CostSpec{}, objectives::EnsembleSpec{},
                                    constraints, control::EsoDiscretisation::kZeroOrderHold, threads);
}

}  // namespace ladrc::testing
