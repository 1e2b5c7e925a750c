#pragma once
// One entry of a job's "stages" (docs/jobs.md): its name, the loops it tunes, the box of each
// tuned gain ("scale", "bounds"), its scenarios, and the overrides of the job's settings.

#include <string>
#include <vector>

#include "config/job.hpp"
#include "config/json_reader.hpp"
#include "config/overrides_loader.hpp"

namespace ladrc::config {

// What a stage inherits from its job.
struct StageContext {
  const StageSettings& defaults;          // the job-level "cost", "optimizer", ...
  const plant::QuadrotorParams& plant;    // the job's nominal plant: default boxes, scenarios
  const std::string& base_dir;            // resolves scenario files ("" = embedded configs)
  const std::vector<StageSpec>& earlier;  // the stages before it, for unique names
  std::vector<InputFile>& inputs;         // receives every file the stage reads
};

// The stage at `s` (the object at /stages/<index>); every problem goes to s.issues(). Finishes
// `s`, so that an unknown key of the stage is reported too.
StageSpec parse_stage(ObjectReader& s, std::size_t index, const StageContext& context);

}  // namespace ladrc::config
