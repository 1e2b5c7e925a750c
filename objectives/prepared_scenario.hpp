#pragma once
// A scenario made ready to fly many times: the true plant built, the noise realised, the
// step events found. Preparing allocates; flying a prepared scenario does not.

#include <array>
#include <vector>

#include "control/mixer_inverse.hpp"
#include "objectives/noise_table.hpp"
#include "objectives/scenario.hpp"
#include "plant/quadrotor_params.hpp"
#include "plant/quadrotor_plant.hpp"

namespace ladrc::objectives {

struct PreparedScenario {
  Scenario scenario;
  plant::QuadrotorParams nominal;  // the controller's model of the aircraft
  plant::QuadrotorPlant plant;     // the aircraft as it is (scenario variation applied)
  NoiseTable noise;
  std::array<std::vector<StepEvent>, kChannelCount> events;  // per channel, time order
  std::array<double, plant::kStateSize> noise_scale{};        // per signal, as used
  control::MixerGeometry<double> mixer{};                     // nominal allocation geometry
  double hover_rotor_speed = 0.0;                             // nominal [rad/s]
  int steps = 0;                                              // control periods to fly
};

// Throws std::invalid_argument with every problem of the scenario or parameters.
PreparedScenario prepare_scenario(const Scenario& scenario, const plant::QuadrotorParams& nominal,
                                  RolloutPurpose purpose = RolloutPurpose::kEvaluation);

}  // namespace ladrc::objectives
