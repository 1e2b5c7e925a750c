#pragma once
// The sample time a job's gains are tuned at is the one its flights fly: a scenario file may
// set its own `plant.sample_time`, and a discrete controller's gains hold for the rate they
// were tuned at only (docs/integration.md). So every flight of a job must share one sample
// time, and that one, not the job's `plant` default, is what gains.json and gains.hpp record.

#include "config/job.hpp"
#include "config/json_reader.hpp"

namespace ladrc::config {

// Reports at the first flight whose sample time differs from the first flight's (the pointer
// of its stage's scenarios entry, both times named); otherwise sets job.plant.sample_time to
// the flights' common sample time, so that everything read from the job's nominal model
// (outputs, loop margins, the objective's nominal model) states the rate that was flown.
void settle_flown_sample_time(Job& job, JsonIssues& issues);

}  // namespace ladrc::config
