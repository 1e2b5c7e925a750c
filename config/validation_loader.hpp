#pragma once
// The job's "validation" object (docs/jobs.md, "Validation"): which fresh noise seeds the
// validation flights use. Read after the stages, whose flights' seeds it must avoid.
//
//   "noise_seeds": N   (integer in [0, 1000], default 20) the first N seeds counting up from
//                      kValidationSeedBase that no noisy flight of any stage uses
//   "noise_seeds": [s, ...]  those seeds; one that a noisy training flight uses, or a repeat,
//                      is refused at /validation/noise_seeds/K
//   0 or []            validation off (job.validation.off_reason says so)

#include <cstdint>
#include <set>

#include "config/job.hpp"
#include "config/json_reader.hpp"

namespace ladrc::config {

// Where the default validation seeds start: far above the small seeds jobs train on.
inline constexpr std::uint64_t kValidationSeedBase = 1000001;
inline constexpr int kDefaultValidationSeeds = 20;

// The noise seeds of every flight with noise (level > 0) of `stages`.
std::set<std::uint64_t> training_noise_seeds(const std::vector<StageSpec>& stages);

// Fills job.validation from the optional "validation" object of `r` (the job's top level);
// job.stages must already be parsed. Problems go to r.issues().
void parse_validation(ObjectReader& r, Job& job);

}  // namespace ladrc::config
