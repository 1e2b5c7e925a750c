#pragma once
// What `tune` leaves in --out DIR, each file written atomically:
//   gains.json   DESIGN.md section 4's gains file (tuned loops under "controllers", the
//                fixed gains of the other loops under "fixed"), with provenance
//   table.md     the Table-3-style table: one row per controller, grouped by stage
//   table.csv    the same rows for machines
//   gains.hpp    constexpr gains per loop for another build (identifiers validated)
//   history.csv  per stage and iteration: evaluations, best, mean, wall seconds
//   metrics.json per stage and scenario: metrics of the job's initial gains, of the gains
//                the stage was handed, of the stage's tuned gains, and of the final gains

#include <string>

#include "config/job.hpp"
#include "config/json_reader.hpp"
#include "tuning/tuner.hpp"

namespace ladrc::tuning {

config::Json gains_json(const config::Job& job, const TuneOutcome& outcome);
std::string table_markdown(const config::Job& job, const TuneOutcome& outcome);
std::string table_csv(const TuneOutcome& outcome);
std::string gains_header(const config::Job& job, const TuneOutcome& outcome);
std::string history_csv(const TuneOutcome& outcome);
// Per stage and scenario the metrics and costs; "margins": each loop of the final gains
// (objectives/loop_margins.hpp), null where a margin is infinite or the loop unstable.
config::Json metrics_json(const config::Job& job, const TuneOutcome& outcome);

// Writes all six; throws InputError if DIR is not writable.
void write_tune_outputs(const std::string& dir, const config::Job& job, const TuneOutcome& outcome);

}  // namespace ladrc::tuning
