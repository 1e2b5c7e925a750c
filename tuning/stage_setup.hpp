#pragma once
// Builds one stage of a job into what an optimiser needs: the objective (flying its
// scenarios) and the box of its gains. Shared by `tune` and `compare`, so that a comparison
// scores optimisers on exactly the problem the tuner solves.

#include <memory>

#include "config/job.hpp"
#include "objectives/stage_objective.hpp"
#include "optimizer/bounds_scaling.hpp"

namespace ladrc::tuning {

// `base`: the gains of every loop the stage does not tune. Throws InputError naming the job
// and stage when a scenario cannot be prepared.
std::unique_ptr<objectives::StageObjective> make_stage_objective(const config::Job& job, const config::StageSpec& stage,
                                                                 const objectives::LadrcGainSet& base, int threads);
optimizer::BoxScaling stage_box(const config::StageSpec& stage);
// Each stage's optimiser seed, from the job seed and the stage's position in the job.
std::uint64_t stage_seed(std::uint64_t job_seed, std::size_t stage_index);

}  // namespace ladrc::tuning
