#pragma once
// Runs a job's stages in order, each an optimisation over its loops' gains scored by an
// objectives::StageObjective, feeding each stage's tuned gains to the next. Writes
// checkpoints as it goes and resumes from one bit for bit (evaluation_log.hpp).

#include <array>
#include <csignal>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/job.hpp"
#include "optimizer/summary.hpp"
#include "simulation/rollout_metrics.hpp"
#include "tuning/checkpoint.hpp"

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

// Set by the signal handlers that `tune` installs; read between batches.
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
  optimizer::Summary summary;
  std::uint64_t seed = 0;
};

struct TuneOutcome {
  std::vector<StageOutcome> stages;
  objectives::LadrcGainSet gains{};
  std::array<std::string, control::kLoopCount> tuned_by{};  // stage that tuned each loop, "" if none
  double wall_seconds = 0.0;
  std::size_t evaluations = 0;
  int threads = 1;  // per process
  // What was asked for: --threads, else the job's `threads` (0: every core). Unlike the
  // count above it does not depend on the machine, so gains.json can record it and still be
  // byte-identical across machines, thread counts and rank counts.
  int threads_setting = 0;
  int ranks = 1;                    // processes (MPI ranks) that flew the rollouts
  std::string layout;               // ranks, threads and hosts in words when ranks > 1
  std::size_t guarded_flights = 0;  // flights no stage may regress on (0: guard off)
};

struct TuneSettings {
  std::string out_dir = "out";
  int threads = 0;         // 0: the job's value (whose 0 means every core)
  std::string only_stage;  // run this stage alone, from the job's initial gains
  output::Progress* progress = nullptr;
  // Flies the batches (stage_evaluator.hpp); null: a LocalStageEvaluator, this process alone.
  StageEvaluator* evaluator = nullptr;
};

// The threads a run uses per process: `threads_option` (--threads) when > 0, else the job's
// `threads`, whose 0 means every core.
int resolve_threads(int threads_option, const config::Job& job);

// `checkpoint` holds the logs to replay (empty for a fresh run) and receives the new ones.
TuneOutcome run_tune(const config::Job& job, const TuneSettings& settings, Checkpoint& checkpoint);

}  // namespace ladrc::tuning
