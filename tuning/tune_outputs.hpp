#pragma once
// What `tune` leaves in --out DIR, as one set that replaces the previous one in a single
// atomic step (output/file_set.hpp: DIR/NAME links into the committed generation):
//   gains.json   DESIGN.md section 4's gains file (tuned loops under "controllers", the
//                fixed gains of the other loops under "fixed"), with provenance
//   table.md     the Table-3-style table: one row per controller, grouped by stage
//   table.csv    the same rows for machines
//   gains.hpp    constexpr gains per loop for another build (identifiers validated)
//   history.csv  per stage and iteration: evaluations, best, mean, wall seconds
//   metrics.json per stage and scenario: metrics of the job's initial gains, of the gains
//                the stage was handed, of the stage's tuned gains, and of the final gains

#include <optional>
#include <string>
#include <vector>

#include "config/job.hpp"
#include "config/json_reader.hpp"
#include "output/directory_lock.hpp"
#include "tuning/checkpoint.hpp"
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

// The six names above, in that order.
const std::vector<std::string>& tune_output_names();

// Makes DIR ready for a run, before any work: refuses (InputError naming `flag`) an output
// name or checkpoint.json occupied by something tune does not replace, creates DIR, locks it
// for this process (a second run exits 2 naming the holder's pid) and removes what a killed
// run left. The lock lasts as long as the returned object.
output::DirectoryLock claim_tune_directory(const std::string& dir, const std::string& flag);

// The two halves of claim_tune_directory, for `--resume`, which reads its checkpoint under
// the lock and may still be refused: lock_tune_directory checks and locks DIR and writes
// nothing — nullopt when DIR has no lock file yet, which no run can then be holding (the
// caller claims the directory once the checkpoint passed); settle_tune_directory then
// records the holder and removes what a killed run left.
std::optional<output::DirectoryLock> lock_tune_directory(const std::string& dir, const std::string& flag);
void settle_tune_directory(output::DirectoryLock& lock, const std::string& dir);

// Commits all six as one set, then saves `checkpoint` (marked complete by run_tune) into DIR,
// so that the file says complete only beside the outputs it produced. Throws OutputError
// naming the file when writing fails (the previous set stays whole), InputError when an
// output name is occupied by something tune does not replace.
void write_tune_outputs(const std::string& dir, const config::Job& job, const TuneOutcome& outcome,
                        const Checkpoint& checkpoint);

}  // namespace ladrc::tuning
