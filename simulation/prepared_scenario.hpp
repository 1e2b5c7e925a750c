#pragma once
// A scenario made ready to fly many times: the true plant built, the noise realised, the
// step events found. Preparing allocates; flying a prepared scenario does not.

#include <array>
#include <vector>

#include "control/fault_processor.hpp"
#include "control/mixer.hpp"
#include "plant/quadrotor_params.hpp"
#include "plant/quadrotor_plant.hpp"
#include "simulation/noise_table.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::simulation {

struct PreparedScenario {
  Scenario scenario;
  plant::QuadrotorParams nominal;  // the controller's model of the aircraft
  plant::QuadrotorPlant plant;     // the aircraft as it is (scenario variation applied)
  NoiseTable noise;
  std::array<std::vector<StepEvent>, kChannelCount> events;  // per channel, time order
  std::array<double, plant::kStateSize> noise_scale{};       // per signal, as used
  control::MixerGeometry<double> mixer{};                    // nominal allocation geometry
  double hover_rotor_speed = 0.0;                            // nominal [rad/s]
  double tilt_limit = 0.0;                                   // the cascades' tilt command limit [rad]
  int steps = 0;                                             // control periods to fly
  // r(t_k) per channel for every period, evaluated once: a reference is a pure function of
  // time, and evaluating steps, waves and sines in every rollout cost 4 % of its instructions.
  std::vector<std::array<double, kChannelCount>> references;
  // Configured iff the flight uses the fault processor (scenario.fault_processor.enabled);
  // fly() puts it between the cascade and the mixer. Built from the nominal model.
  control::FaultProcessor<double> fault_processor{};
};

// Throws std::invalid_argument with every problem of the scenario or parameters.
PreparedScenario prepare_scenario(const Scenario& scenario, const plant::QuadrotorParams& nominal,
                                  RolloutPurpose purpose = RolloutPurpose::kEvaluation);

// Switches the fault processor of an already prepared scenario on or off (a job's override)
// without realising the noise again; also updates p.scenario.fault_processor. Throws
// std::invalid_argument when filter_tau is not a time in [0, 10] s.
void set_fault_processor(PreparedScenario& p, const FaultProcessorSpec& spec);

}  // namespace ladrc::simulation
