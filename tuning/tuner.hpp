#pragma once
// The tuner as a library: a job in, tuned gains and the metrics behind them out.
//
//   in:  a config::Job (config/job_loader.hpp reads one, or build it in C++), TuneSettings
//        (threads, one stage alone, progress, where checkpoints go, who flies the batches)
//        and a Checkpoint: empty for a fresh run, or one loaded to resume.
//   out: a TuneOutcome: the final gains, which stage tuned each loop, and per stage its
//        costs and per-scenario metrics before and after it, with the job's initial gains
//        and with the final gains, and the optimiser's summary. tune_outputs.hpp turns it
//        into the files `tune` writes; the tuner itself writes only checkpoints.
//
// The run, step by step (tuner.cpp): the no-regression guard flies every guarded flight with
// the initial gains (stage_guard.hpp); then the stage loop runs each stage in job order from
// the gains the previous one left: it flies the stage's scenarios with its starting gains,
// minimises over the stage's gains with the stage's optimiser, replaying the checkpoint's
// batches of the stage first and flying the rest (stage_batches.hpp), and keeps the optimum
// only if its guarded cost beats the start's; then its validation flights, unseen by the
// optimiser, are flown with the kept gains and the job's initial ones (stage_validation.hpp),
// for the progress line only. Last, every stage's scenarios are flown with the job's initial
// and final gains, and its validation flights with the final gains. The checkpoint is written
// at every stage's end, now and then during a stage, on a stop request and at the end.
//
// Deterministic: the outcome depends on the job (with its seed) alone, never on the thread
// count, the StageEvaluator, or whether the run was interrupted and resumed — a resumed run
// replays its logged batches bit for bit (evaluation_log.hpp). tests/tuner_test.cpp.

#include <array>
#include <csignal>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/job.hpp"
#include "optimizer/summary.hpp"
#include "simulation/rollout_metrics.hpp"
#include "tuning/checkpoint.hpp"
#include "tuning/stage_validation.hpp"

namespace ladrc::output {
class Progress;
}

namespace ladrc::tuning {

class StageEvaluator;

// Raised at a batch boundary after SIGINT or SIGTERM, once the checkpoint is written.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Set by the signal handlers that `tune` installs (or by anyone who wants the run to stop);
// read before every live batch.
extern volatile std::sig_atomic_t g_stop_requested;
void install_stop_handlers();

struct StageOutcome {
  std::string name;
  std::vector<control::Loop> loops;
  objectives::LadrcGainSet before{};  // gains entering the stage
  objectives::LadrcGainSet after{};   // gains leaving it (before, if tuning did not improve)
  double cost_before = 0.0;
  double cost_after = 0.0;
  bool improved = false;
  std::vector<std::string> scenario_names;
  std::vector<double> scenario_weights;
  std::vector<simulation::RolloutMetrics> metrics_before, metrics_after;
  std::vector<double> scenario_costs_before, scenario_costs_after;
  // The same scenarios flown with the job's initial gains and with the job's final gains
  // (after every stage), so a user sees what the whole run changed on each.
  std::vector<simulation::RolloutMetrics> metrics_job_initial, metrics_final;
  std::vector<double> scenario_costs_job_initial, scenario_costs_final;
  double cost_job_initial = 0.0, cost_final = 0.0;
  // The stage's validated cost (stage_validation.hpp) of `after` and of the job's initial
  // gains when the stage ended; 0 when validation is off.
  double validated_after = 0.0, validated_job_initial = 0.0;
  optimizer::Summary summary;
  std::uint64_t seed = 0;
};

struct TuneOutcome {
  std::vector<StageOutcome> stages;
  objectives::LadrcGainSet gains{};
  std::array<std::string, control::kLoopCount> tuned_by{};  // stage that tuned each loop, "" if none
  double wall_seconds = 0.0;
  double validation_seconds = 0.0;  // of wall_seconds, spent on the validation flights
  std::size_t evaluations = 0;
  int threads = 1;  // per process
  // What was asked for: --threads, else the job's `threads` (0: every core). Unlike the
  // count above it does not depend on the machine, so gains.json can record it and still be
  // byte-identical across machines, thread counts and rank counts.
  int threads_setting = 0;
  int ranks = 1;                    // processes (MPI ranks) that flew the rollouts
  std::string layout;               // ranks, threads and hosts in words when ranks > 1
  std::size_t guarded_flights = 0;  // flights no stage may regress on (0: guard off)
  // Every stage's validation flights flown with the final, the job-initial and the stage's
  // own tuned gains (stage_validation.hpp); they changed nothing above.
  ValidationOutcome validation;
};

struct TuneSettings {
  std::string out_dir;     // where checkpoint.json is written; empty: nowhere
  int threads = 0;         // 0: the job's value (whose 0 means every core)
  std::string only_stage;  // run this stage alone, from the job's initial gains
  output::Progress* progress = nullptr;
  // Flies the batches (stage_evaluator.hpp); null: a LocalStageEvaluator, this process alone.
  StageEvaluator* evaluator = nullptr;
};

// The threads a run uses per process: `threads_option` (--threads) when > 0, else the job's
// `threads`, whose 0 means every core.
int resolve_threads(int threads_option, const config::Job& job);

// Runs the job. `checkpoint` holds the logs to replay (empty for a fresh run) and receives
// the new ones; its job fields are only written to the checkpoint file. Throws InputError
// for an unknown only_stage or a bad stage, ReplayMismatch when the checkpoint is not this
// run's, Interrupted after a stop request, and whatever the evaluator throws.
TuneOutcome run_tune(const config::Job& job, const TuneSettings& settings, Checkpoint& checkpoint);

}  // namespace ladrc::tuning
