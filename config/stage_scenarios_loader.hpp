#pragma once
// The "scenarios" list of a stage (docs/jobs.md): each entry a scenario file, or an object
// with the file, a weight and "variants" (noise seeds, mass and inertia scales, rotor faults)
// whose cross product becomes one flight each. A scenario's own problems are reported
// against the scenario file, under the entry's pointer in the job.

#include <string>
#include <vector>

#include "config/job.hpp"
#include "config/job_files.hpp"
#include "config/json_reader.hpp"
#include "plant/quadrotor_params.hpp"

namespace ladrc::config {

// Most training flights of one stage (entries times their variants): each is prepared and
// kept in memory for the run, and a million variant combinations once exhausted it.
inline constexpr std::size_t kMaxFlightsPerStage = 10000;

// Appends the flights of `list` (the value at `pointer`) to `out`, and every file read to
// `inputs`. Files are read relative to `base_dir`, or from the embedded configs when it is
// empty; each flies `job_plant` unless its scenario file overrides the plant.
void parse_stage_scenarios(const Json& list, const std::string& pointer, JsonIssues& issues,
                           const std::string& base_dir, const plant::QuadrotorParams& job_plant,
                           std::vector<StageScenarioSpec>& out, std::vector<InputFile>& inputs);

}  // namespace ladrc::config
