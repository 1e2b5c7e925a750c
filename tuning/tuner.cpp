#include "tuning/tuner.hpp"

#include <chrono>
#include <memory>

#include "config/input_error.hpp"
#include "objectives/stage_objective.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "output/progress.hpp"
#include "parallel/parallel_for.hpp"
#include "tuning/stage_batches.hpp"
#include "tuning/stage_evaluator.hpp"
#include "tuning/stage_guard.hpp"
#include "tuning/stage_setup.hpp"

namespace ladrc::tuning {

volatile std::sig_atomic_t g_stop_requested = 0;

namespace {

void request_stop(int) { g_stop_requested = 1; }

std::size_t expected_evaluations(const optimizer::OptimizerOptions& o) {
  if (o.stop.budget > 0) return o.stop.budget;
  if (o.name == "pso" || o.name == "hpso") return o.pso.swarm_size * (o.stop.iterations + 1);
  return 0;
}

// The job's stages the run tunes, in job order: every one, or the one `only_stage` names.
std::vector<std::size_t> stages_to_run(const config::Job& job, const std::string& only_stage) {
  std::vector<std::size_t> stages;
  for (std::size_t i = 0; i < job.stages.size(); ++i) {
    if (only_stage.empty() || job.stages[i].name == only_stage) stages.push_back(i);
  }
  if (stages.empty()) {
    std::string names;
    for (const config::StageSpec& s : job.stages) names += " " + s.name;
    throw config::InputError("--stage " + only_stage + ": no such stage in " + job.source + "; stages are" + names);
  }
  return stages;
}

// What every stage of one run shares.
struct Run {
  const config::Job& job;
  const TuneSettings& settings;
  const std::vector<std::size_t>& stages;  // indices into job.stages, in the order they run
  const JobGuard& guard;
  StageEvaluator& evaluator;
  Checkpoint& checkpoint;
  CheckpointWriter& checkpoints;
};

// One stage, at `position` in run.stages, tuned with `objective` (built from the gains it
// starts from): flies its scenarios with those gains, minimises its guarded cost over its
// gains, and keeps the optimum only if its guarded cost beats the start's.
StageOutcome run_stage(const Run& run, std::size_t position, const objectives::StageObjective& objective) {
  const std::size_t index = run.stages[position];
  const config::StageSpec& spec = run.job.stages[index];
  output::Progress* progress = run.settings.progress;
  StageOutcome stage;
  stage.name = spec.name;
  stage.loops = spec.loops;
  stage.before = objective.base();
  for (const auto& s : objective.scenarios()) {
    stage.scenario_names.push_back(s.name);
    stage.scenario_weights.push_back(s.weight);
  }
  stage.cost_before = objective.cost(stage.before);
  stage.scenario_costs_before = objective.scenario_costs(stage.before);
  stage.metrics_before = objective.metrics(stage.before);
  // Penalties are in units of the stage's own cost at its start.
  const StageGuard guard = run.guard.for_stage(position, objective, stage.cost_before);
  const double guarded_before = guard.cost(stage.before, stage.cost_before);
  if (progress)
    progress->begin_stage(spec.name, static_cast<int>(position), static_cast<int>(run.stages.size()),
                          expected_evaluations(spec.optimizer));

  StageBatches batches({spec.name, objective, run.evaluator, guard, run.checkpoints, progress},
                       run.checkpoint.stage_batches[index], guarded_before);
  const optimizer::Problem problem(stage_box(spec), batches.objective(), run.job.name + "/" + spec.name);
  optimizer::OptimizerOptions options = spec.optimizer;
  // Each stage draws its own random streams from the job seed.
  options.seed = stage_seed(run.job.seed, index);
  if (progress) {
    const std::size_t total = options.stop.iterations;
    options.stop.on_iteration = [progress, total](std::size_t completed) { progress->iteration(completed, total); };
  }
  stage.seed = options.seed;
  try {
    stage.summary = optimizer::minimize(problem, options);
  } catch (const std::invalid_argument& e) {
    throw config::InputError(run.job.source + ": stage " + spec.name + ": " + e.what());
  }

  const objectives::LadrcGainSet candidate = objective.gains_at(stage.summary.best_x);
  const double candidate_cost = objective.cost(candidate);
  stage.improved = guard.cost(candidate, candidate_cost) < guarded_before;
  stage.after = stage.improved ? candidate : stage.before;
  stage.cost_after = stage.improved ? candidate_cost : stage.cost_before;
  stage.scenario_costs_after = objective.scenario_costs(stage.after);
  stage.metrics_after = objective.metrics(stage.after);
  if (progress) {
    progress->end_stage({{"stage", spec.name},
                         {"cost_before", stage.cost_before},
                         {"cost_after", stage.cost_after},
                         {"evaluations", stage.summary.evaluations},
                         {"stop_reason", optimizer::to_string(stage.summary.stop_reason)},
                         {"improved", stage.improved}});
  }
  return stage;
}

// Every stage's scenarios flown with the job's initial gains and with the final gains, so
// that the outputs show what the whole run changed on each. `objectives[i]` tuned
// outcome.stages[i].
void score_initial_and_final_gains(const config::Job& job,
                                   const std::vector<std::unique_ptr<objectives::StageObjective>>& objectives,
                                   TuneOutcome& outcome) {
  for (std::size_t i = 0; i < outcome.stages.size(); ++i) {
    StageOutcome& stage = outcome.stages[i];
    const objectives::StageObjective& objective = *objectives[i];
    stage.metrics_job_initial = objective.metrics(job.initial_gains);
    stage.scenario_costs_job_initial = objective.scenario_costs(job.initial_gains);
    stage.cost_job_initial = objective.cost(job.initial_gains);
    stage.metrics_final = objective.metrics(outcome.gains);
    stage.scenario_costs_final = objective.scenario_costs(outcome.gains);
    stage.cost_final = objective.cost(outcome.gains);
  }
}

}  // namespace

void install_stop_handlers() {
  g_stop_requested = 0;
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int resolve_threads(int threads_option, const config::Job& job) {
  return threads_option > 0 ? threads_option : parallel::thread_count(job.threads);
}

TuneOutcome run_tune(const config::Job& job, const TuneSettings& settings, Checkpoint& checkpoint) {
  const auto start = std::chrono::steady_clock::now();
  TuneOutcome outcome;
  outcome.gains = job.initial_gains;
  const int threads = resolve_threads(settings.threads, job);
  outcome.threads = threads;
  outcome.threads_setting = settings.threads > 0 ? settings.threads : job.threads;
  const std::vector<std::size_t> stages = stages_to_run(job, settings.only_stage);
  checkpoint.stage_batches.resize(job.stages.size());

  const JobGuard guard(job, stages, threads);
  outcome.guarded_flights = guard.flight_count();
  LocalStageEvaluator local;
  CheckpointWriter checkpoints(checkpoint, settings.out_dir, job.checkpoint_every);
  const Run run{job,        settings,   stages, guard, settings.evaluator ? *settings.evaluator : local,
                checkpoint, checkpoints};

  // The stage loop: each stage starts from the gains the previous one left.
  std::vector<std::unique_ptr<objectives::StageObjective>> objectives;
  for (std::size_t position = 0; position < stages.size(); ++position) {
    const config::StageSpec& spec = job.stages[stages[position]];
    objectives.push_back(make_stage_objective(job, spec, outcome.gains, threads));
    run.evaluator.begin_stage(stages[position], *objectives.back());
    StageOutcome stage = run_stage(run, position, *objectives.back());
    outcome.gains = stage.after;
    for (control::Loop l : spec.loops) outcome.tuned_by[control::loop_index(l)] = spec.name;
    outcome.evaluations += stage.summary.evaluations;
    outcome.stages.push_back(std::move(stage));
    checkpoints.save();
  }
  score_initial_and_final_gains(job, objectives, outcome);
  checkpoint.complete = true;
  checkpoints.save();
  outcome.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace ladrc::tuning
