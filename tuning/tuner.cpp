#include "tuning/tuner.hpp"

#include <algorithm>
#include <chrono>
#include <memory>

#include "config/input_error.hpp"
#include "objectives/stage_objective.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "output/progress.hpp"
#include "parallel/parallel_for.hpp"
#include "tuning/stage_batches.hpp"
#include "tuning/stage_cost.hpp"
#include "tuning/stage_evaluator.hpp"
#include "tuning/stage_guard.hpp"
#include "tuning/stage_setup.hpp"

namespace ladrc::tuning {

volatile std::sig_atomic_t g_stop_requested = 0;

namespace {

void request_stop(int) { g_stop_requested = 1; }

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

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

// Where the stage's optimiser is named: its own "optimizer" when it has one with a "name",
// else the job's.
std::string optimizer_pointer(const config::Job& job, std::size_t stage) {
  const config::Json json = config::Json::parse(job.text, nullptr, /*allow_exceptions=*/false);
  const config::Json::json_pointer own("/stages/" + std::to_string(stage) + "/optimizer/name");
  return json.contains(own) ? own.to_string() : "/optimizer/name";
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
    // The optimiser refused its options, which come from the name ("nlopt:<NAME>[+<LOCAL>]")
    // and the keys beside it: point at the name the stage took.
    throw config::InputError(run.job.source + ":" + optimizer_pointer(run.job, index) + ": stage " + spec.name + ": " +
                             e.what());
  }

  const objectives::LadrcGainSet candidate = objective.gains_at(stage.summary.best_x);
  const double candidate_cost = objective.cost(candidate);
  stage.improved = guard.cost(candidate, candidate_cost) < guarded_before;
  stage.after = stage.improved ? candidate : stage.before;
  stage.cost_after = stage.improved ? candidate_cost : stage.cost_before;
  stage.scenario_costs_after = objective.scenario_costs(stage.after);
  stage.metrics_after = objective.metrics(stage.after);
  return stage;
}

// The stage's end on the progress line: its training costs, and its validated costs when
// validation is on.
void report_stage_end(output::Progress* progress, const StageOutcome& stage, bool validated) {
  if (!progress) return;
  const auto or_null = [validated](double v) { return validated ? config::Json(v) : config::Json(nullptr); };
  progress->end_stage({{"stage", stage.name},
                       {"cost_before", stage.cost_before},
                       {"cost_after", stage.cost_after},
                       {"validated_after", or_null(stage.validated_after)},
                       {"validated_job_initial", or_null(stage.validated_job_initial)},
                       {"evaluations", stage.summary.evaluations},
                       {"stop_reason", optimizer::to_string(stage.summary.stop_reason)},
                       {"improved", stage.improved}});
}

// What validation keeps of a stage between its end and the run's end.
struct StageValidationRun {
  std::unique_ptr<StageValidation> flights;
  std::vector<ValidationStats> stage_tuned, job_initial;
};

// The stage's validation flights flown with its kept gains and the job's initial gains.
StageValidationRun validate_stage(const config::Job& job, const config::StageSpec& spec, int threads,
                                  StageOutcome& stage) {
  StageValidationRun run{std::make_unique<StageValidation>(job, spec, threads), {}, {}};
  const objectives::LadrcGainSet gains[] = {stage.after, job.initial_gains};
  const std::vector<double> costs = run.flights->fly(gains);
  const std::size_t n = run.flights->flight_count();
  run.stage_tuned = run.flights->entry_stats(std::span<const double>(costs).first(n));
  run.job_initial = run.flights->entry_stats(std::span<const double>(costs).subspan(n, n));
  stage.validated_after = run.flights->stage_cost(run.stage_tuned);
  stage.validated_job_initial = run.flights->stage_cost(run.job_initial);
  return run;
}

// Every stage's validation flights flown with the final gains, beside what its end left.
// `runs[i]` validated outcome.stages[i].
void validate_final_gains(const std::vector<StageValidationRun>& runs, TuneOutcome& outcome) {
  ValidationOutcome& v = outcome.validation;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const StageOutcome& stage = outcome.stages[i];
    const StageValidation& flights = *runs[i].flights;
    const std::vector<double> costs = flights.fly(std::span<const objectives::LadrcGainSet>(&outcome.gains, 1));
    const std::vector<ValidationStats> final_stats = flights.entry_stats(costs);
    StageValidationOutcome s;
    s.stage = stage.name;
    s.train_cost = stage.cost_final;
    s.final = flights.stage_cost(final_stats);
    s.job_initial = stage.validated_job_initial;
    s.stage_tuned = stage.validated_after;
    for (std::size_t e = 0; e < flights.entries().size(); ++e) {
      const ValidationEntry& entry = flights.entries()[e];
      double train = 0.0;
      for (std::size_t f : entry.training) train += stage.scenario_costs_final[f];
      s.scenarios.push_back({entry.scenario, entry.weight, entry.unseen, entry.count,
                             train / static_cast<double>(entry.training.size()), final_stats[e], runs[i].job_initial[e],
                             runs[i].stage_tuned[e]});
    }
    v.stages.push_back(std::move(s));
  }
}

// The run's last progress line: per stage the final gains' training cost and, when
// validation is on, their validated cost and the job-initial gains' validated cost.
config::Json final_summary(const TuneOutcome& outcome) {
  config::Json stages = config::Json::array(), worse = config::Json::array();
  for (std::size_t i = 0; i < outcome.stages.size(); ++i) {
    config::Json s = {{"stage", outcome.stages[i].name}, {"train_cost", outcome.stages[i].cost_final}};
    if (outcome.validation.enabled()) {
      const StageValidationOutcome& v = outcome.validation.stages[i];
      s["validated"] = v.final;
      s["validated_job_initial"] = v.job_initial;
      for (const ScenarioValidation& sc : v.scenarios) {
        if (sc.worse_than_job_initial()) worse.push_back(v.stage + "/" + sc.scenario);
      }
    }
    stages.push_back(std::move(s));
  }
  return {{"stages", stages}, {"validation_seeds", outcome.validation.seeds.size()}, {"worse_than_job_initial", worse}};
}

// Said once, before the first stage: what validation will fly, and which scenarios offer no
// unseen flight.
void announce_validation(output::Progress* progress, const config::Job& job, const std::vector<std::size_t>& stages) {
  if (!progress) return;
  if (job.validation.noise_seeds.empty()) {
    progress->message("validation off: " + job.validation.off_reason);
    return;
  }
  std::vector<std::string> quiet;
  bool any_noise = false;
  for (std::size_t i : stages) {
    for (const config::StageScenarioSpec& f : job.stages[i].scenarios) {
      any_noise |= f.scenario.noise.enabled();
      if (!f.scenario.noise.enabled() && std::find(quiet.begin(), quiet.end(), f.scenario.name) == quiet.end())
        quiet.push_back(f.scenario.name);
    }
  }
  std::string text =
      "validation: " + std::to_string(job.validation.noise_seeds.size()) + " fresh noise seeds on every noisy scenario";
  if (!any_noise) {
    text =
        "validation: no scenario of the job has noise, so it flies the job's variants only: every validation "
        "flight is a training flight";
  } else if (!quiet.empty()) {
    text += "; without noise, validated on their training flights only:";
    for (const std::string& q : quiet) text += " " + q;
  }
  progress->message(text);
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
    stage.cost_job_initial = stage_cost(objective, job.initial_gains);
    stage.metrics_final = objective.metrics(outcome.gains);
    stage.scenario_costs_final = objective.scenario_costs(outcome.gains);
    stage.cost_final = stage_cost(objective, outcome.gains);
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
  // Validation flights decide nothing: they are flown here, on this process, after a stage
  // is decided, and never reach the evaluator, the log or the guard.
  const bool validating = !job.validation.noise_seeds.empty();
  outcome.validation.seeds = job.validation.noise_seeds;
  outcome.validation.off_reason = job.validation.off_reason;
  announce_validation(settings.progress, job, stages);
  std::vector<std::unique_ptr<objectives::StageObjective>> objectives;
  std::vector<StageValidationRun> validations;
  for (std::size_t position = 0; position < stages.size(); ++position) {
    const config::StageSpec& spec = job.stages[stages[position]];
    objectives.push_back(make_stage_objective(job, spec, outcome.gains, threads));
    run.evaluator.begin_stage(stages[position], *objectives.back());
    StageOutcome stage = run_stage(run, position, *objectives.back());
    if (validating) {
      const auto validation_start = std::chrono::steady_clock::now();
      validations.push_back(validate_stage(job, spec, threads, stage));
      outcome.validation_seconds += seconds_since(validation_start);
    }
    report_stage_end(settings.progress, stage, validating);
    outcome.gains = stage.after;
    for (control::Loop l : spec.loops) outcome.tuned_by[control::loop_index(l)] = spec.name;
    outcome.evaluations += stage.summary.evaluations;
    outcome.stages.push_back(std::move(stage));
    checkpoints.save();
  }
  score_initial_and_final_gains(job, objectives, outcome);
  if (validating) {
    const auto validation_start = std::chrono::steady_clock::now();
    validate_final_gains(validations, outcome);
    outcome.validation_seconds += seconds_since(validation_start);
  }
  if (settings.progress) settings.progress->end_run(final_summary(outcome));
  // Every batch is logged and saved at its stage's end; the file is marked complete only
  // with the outputs (tune_outputs.hpp), so on disk it never claims a set that is not there.
  checkpoint.complete = true;
  outcome.wall_seconds = seconds_since(start);
  return outcome;
}

}  // namespace ladrc::tuning
