#pragma once
// Where a job's scenarios fly other plant keys than the job's airframe (a scenario's own
// "plant" keys take precedence, docs/jobs.md "Plant"): what `ladrc-tune validate` tells, so
// that a job's airframe silently replaced for one scenario does not go unseen.

#include <vector>

#include "config/job.hpp"

namespace ladrc::config {

// One PlantOverride per stage scenarios entry whose plant differs from job.plant.
std::vector<PlantOverride> find_plant_overrides(const Job& job);

}  // namespace ladrc::config
