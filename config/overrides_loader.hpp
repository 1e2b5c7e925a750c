#pragma once
// The settings a job file gives every stage and a stage may override key by key (docs/jobs.md):
// "cost", "ensemble", "constraints", "fault_processor" and "optimizer". The job level and the
// stage level are read by the same parse_overrides, so the two cannot accept different keys
// or report a problem differently.

#include <optional>

#include "config/json_reader.hpp"
#include "objectives/cost.hpp"
#include "objectives/ensemble.hpp"
#include "objectives/stage_objective.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::config {

struct StageSettings {
  objectives::CostSpec cost;
  objectives::EnsembleSpec ensemble;
  objectives::StageConstraints constraints;
  optimizer::OptimizerOptions optimizer;
  // Set when the job or the stage has a "fault_processor": it then replaces every scenario's.
  std::optional<simulation::FaultProcessorSpec> fault_processor;
};

// Reads the override keys present in `r` (a job or a stage object) on top of `settings`, so a
// stage starts from the job's settings and changes only what it names; every problem goes to
// r.issues() at its JSON pointer. Marks the five keys known to `r`, which the caller finishes.
void parse_overrides(ObjectReader& r, StageSettings& settings);

}  // namespace ladrc::config
