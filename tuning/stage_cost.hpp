#pragma once
// A stage's cost of one gain set: the stage's training flights (the job's airframe, the
// stage's scenarios and variants) scored with the stage's cost, ensemble and constraints. It
// is the figure metrics.json records per stage as "cost_final" for the final gains (and
// "cost_job_initial" for the job's initial ones); `simulate --job` prints it, and any other
// caller (the Python module) reproduces a tuning run's number through this one function.

#include "config/job.hpp"
#include "objectives/controller_setup.hpp"
#include "objectives/stage_objective.hpp"

namespace ladrc::tuning {

// On an objective already built for the stage (tuning/stage_setup.hpp), as the tuner scores.
double stage_cost(const objectives::StageObjective& objective, const objectives::LadrcGainSet& gains);
// Builds the stage's objective and scores `gains` on it; the result does not depend on
// `threads` (0: every core). Throws InputError naming the job and stage when a scenario
// cannot be prepared.
double stage_cost(const config::Job& job, const config::StageSpec& stage, const objectives::LadrcGainSet& gains,
                  int threads = 1);

}  // namespace ladrc::tuning
