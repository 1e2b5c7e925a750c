#include "simulation/prepared_scenario.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/airframe_config.hpp"

namespace ladrc::simulation {
namespace {

void throw_if_any(const std::vector<std::string>& errors, const std::string& what) {
  if (errors.empty()) return;
  std::string message = what + ":";
  for (const std::string& e : errors) message += "\n  " + e;
  throw std::invalid_argument(message);
}

}  // namespace

PreparedScenario prepare_scenario(const Scenario& scenario, const plant::QuadrotorParams& nominal,
                                  RolloutPurpose purpose) {
  throw_if_any(nominal.validate(), "plant parameters");
  throw_if_any(scenario.validate(), "scenario '" + scenario.name + "'");

  PreparedScenario p{scenario, nominal, plant::QuadrotorPlant(nominal, scenario.variation), {}, {}, {}, {}, 0.0, 0.0, 0,
                     {},       {}};
  p.steps = static_cast<int>(std::llround(scenario.duration / nominal.sample_time));
  if (p.steps < 1) throw std::invalid_argument("scenario '" + scenario.name + "': duration is shorter than one sample");
  p.hover_rotor_speed = nominal.hover_rotor_speed();
  p.references.resize(static_cast<std::size_t>(p.steps));
  for (int k = 0; k < p.steps; ++k) {
    for (int c = 0; c < kChannelCount; ++c) p.references[k][c] = scenario.references[c].value(k * nominal.sample_time);
  }
  p.mixer = nominal.airframe().mixer();
  // Every controller is configured with the nominal airframe's limits
  // (control/airframe_config.hpp), so this is the tilt limit of whichever cascade flies p.
  p.tilt_limit = nominal.airframe().limits().tilt_max;

  for (int c = 0; c < kChannelCount; ++c) {
    const ReferenceSignal& ref = scenario.references[c];
    std::vector<StepEvent> events;
    // A reference that starts away from the initial state is a step at t = 0 (the paper's
    // hover at (2, -2, 1) from the origin).
    const double start_value = scenario.initial_state[kChannelState[c]];
    // A tracked sinusoid has no step response to measure.
    const double r0 = ref.value(0.0);
    if (!ref.has_sine && std::abs(r0 - start_value) > 1e-12) events.push_back({0.0, start_value, r0});
    for (const StepEvent& e : ref.step_events(scenario.duration)) events.push_back(e);
    p.events[c] = std::move(events);
  }

  for (int i = 0; i < plant::kStateSize; ++i) {
    double scale = scenario.noise.scale[i];
    if (scale <= 0.0) {
      scale = 0.0;
      for (int c = 0; c < kChannelCount; ++c) {
        if (kChannelState[c] != i) continue;
        for (const StepEvent& e : p.events[c]) scale = std::max(scale, std::abs(e.to - e.from));
      }
      if (scale == 0.0) scale = 1.0;
    }
    p.noise_scale[i] = scale;
  }
  if (scenario.noise.enabled()) {
    p.noise = NoiseTable(scenario.noise, p.noise_scale, hash_name(scenario.name), purpose, p.steps);
  }
  set_fault_processor(p, scenario.fault_processor);
  return p;
}

void set_fault_processor(PreparedScenario& p, const FaultProcessorSpec& spec) {
  if (!std::isfinite(spec.filter_tau) || spec.filter_tau < 0.0 || spec.filter_tau > 10.0)
    throw std::invalid_argument("fault_processor/filter_tau: must be a time in [0, 10] s (0: unfiltered), got " +
                                std::to_string(spec.filter_tau));
  p.scenario.fault_processor = spec;
  p.fault_processor = {};  // unconfigured: fly() passes the commands straight to the mixer
  if (!spec.enabled) return;
  const control::FaultProcessorConfig<double> c =
      control::fault_processor_config(p.nominal.airframe(), p.nominal.sample_time, spec.filter_tau);
  if (!p.fault_processor.configure(c)) throw std::invalid_argument("fault_processor: configuration refused");
}

}  // namespace ladrc::simulation
