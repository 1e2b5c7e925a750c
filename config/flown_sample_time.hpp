#pragma once
// The sample time a job's gains are tuned at is its airframe's (the job's "plant" block or the
// airframe file it names): a discrete controller's gains hold for the rate they were tuned at
// only (docs/integration.md). A scenario file may set its own plant keys, but in a tuning job
// not another `plant.sample_time`: one job, one sample time.

#include "config/job.hpp"
#include "config/json_reader.hpp"

namespace ladrc::config {

// Reports, at the pointer of its stage's scenarios entry, every entry whose flights fly
// another sample time than job.plant's, naming both times and the scenario.
void check_flown_sample_time(const Job& job, JsonIssues& issues);

}  // namespace ladrc::config
