#pragma once
// Job files (docs/jobs.md) to a validated Job. Every problem is reported at once with its
// file and JSON pointer, e.g. "/stages/0/optimizer/swarm_size: must be an integer in
// [2, 100000], got -3"; unknown keys, loop, scenario and optimiser names get a did-you-mean.

#include <string>
#include <string_view>

#include "config/job.hpp"
#include "config/json_reader.hpp"

namespace ladrc::config {

inline constexpr const char* kBuiltinJobName = "built-in configs/paper.json";

// Most control periods all the flights of a job may fly together, training and validation
// (config/scenario_loader.hpp bounds one flight): each flight is prepared once and kept for
// the run at about 150 bytes a period, so this is about 1.5 GB.
inline constexpr long long kMaxJobControlPeriods = 10000000;

// Throws InputError listing every problem.
Job load_job(const std::string& path);
// The paper's job compiled into the binary (configs/paper.json).
Job builtin_job();
// `base_dir` resolves relative scenario paths; empty: the embedded configs.
Job parse_job(const std::string& text, const std::string& source, const std::string& base_dir);

}  // namespace ladrc::config
