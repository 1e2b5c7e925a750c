#pragma once
// Scenario files (configs/scenarios/*.json) to simulation::Scenario. The keys, defaults and
// units are documented in docs/scenarios.md.

#include <optional>
#include <string>

#include "config/json_reader.hpp"
#include "plant/quadrotor_params.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::config {

struct LoadedScenario {
  simulation::Scenario scenario;
  // The airframe it is flown on, with the scenario's own plant keys over it key by key (e.g.
  // substeps): Table 1, or the airframe a gains file was tuned for.
  plant::QuadrotorParams plant;
};

// Throws InputError naming the file and every bad field. `airframe`: what the scenario's
// plant keys override.
LoadedScenario load_scenario(const std::string& path, const plant::QuadrotorParams& airframe = {});
// The same from a file's text; `source` names it in messages.
LoadedScenario load_scenario_text(const std::string& text, const std::string& source,
                                  const plant::QuadrotorParams& airframe = {});
// The same from a file's parsed JSON (possibly edited by the caller); `stem` is the
// scenario's default name.
LoadedScenario load_scenario_json(const Json& json, const std::string& source, const std::string& stem,
                                  const plant::QuadrotorParams& airframe = {});

// Most control periods one flight may have (1e6: 10^4 s at Ts = 0.01 s, ~150 MB prepared).
inline constexpr long long kMaxControlPeriods = 1000000;
// Most reference level changes (steps plus rectangular-wave edges, all channels) one flight
// may have: one per period is already more than a step response can be measured on.
inline constexpr long long kMaxReferenceEvents = 1000000;
// Records a problem at `pointer`/duration unless the scenario flies 1..kMaxControlPeriods
// periods of the plant's sample time, and at the reference (`/references/<channel>/...`)
// whose level changes exceed kMaxReferenceEvents.
void check_control_periods(const simulation::Scenario& s, const plant::QuadrotorParams& p, const std::string& pointer,
                           JsonIssues& issues);

// For embedding a scenario inside another document (jobs): problems go to `issues`.
simulation::Scenario parse_scenario(const Json& json, const std::string& pointer, JsonIssues& issues,
                                    const std::string& default_name);
// Reads the optional plant overrides on top of `base`.
plant::QuadrotorParams parse_plant_params(ObjectReader& reader, plant::QuadrotorParams base);

}  // namespace ladrc::config
