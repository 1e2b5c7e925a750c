#include "tuning/tuner.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "config/input_error.hpp"
#include "objectives/regression_guard.hpp"
#include "objectives/stage_objective.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "output/progress.hpp"
#include "parallel/parallel_for.hpp"
#include "simulation/noise_table.hpp"
#include "tuning/stage_evaluator.hpp"
#include "tuning/stage_setup.hpp"

namespace ladrc::tuning {

volatile std::sig_atomic_t g_stop_requested = 0;

namespace {

void request_stop(int) { g_stop_requested = 1; }

std::size_t expected_evaluations(const optimizer::OptimizerOptions& o) {
  if (o.stop.max_evaluations > 0) return o.stop.max_evaluations;
  if (o.optimizer == "pso" || o.optimizer == "hpso") return o.pso.swarm_size * (o.stop.max_iterations + 1);
  return 0;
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

  std::vector<std::size_t> stage_indices;
  for (std::size_t i = 0; i < job.stages.size(); ++i) {
    if (settings.only_stage.empty() || job.stages[i].name == settings.only_stage) stage_indices.push_back(i);
  }
  if (stage_indices.empty()) {
    std::string names;
    for (const config::StageSpec& s : job.stages) names += " " + s.name;
    throw config::InputError("--stage " + settings.only_stage + ": no such stage in " + job.source + "; stages are" +
                             names);
  }
  checkpoint.stage_batches.resize(job.stages.size());

  // The flights of every stage that runs, each with its cost under the job's initial gains:
  // a stage may not end any flight of itself or of an earlier stage worse than that
  // (objectives/regression_guard.hpp). Later stages' flights are theirs to guard.
  std::vector<std::unique_ptr<objectives::StageObjective>> guarded_stages;
  std::vector<objectives::GuardedFlight> flights;
  std::vector<std::size_t> flights_up_to;  // flights of stage_indices[0..p], for each p
  if (job.no_regression_weight > 0.0) {
    for (std::size_t index : stage_indices) {
      guarded_stages.push_back(make_stage_objective(job, job.stages[index], job.initial_gains, threads));
      const objectives::StageObjective& stage = *guarded_stages.back();
      const std::vector<double> references = stage.scenario_costs(job.initial_gains);
      for (std::size_t s = 0; s < references.size(); ++s)
        flights.push_back({&stage, s, references[s], job.stages[index].name + "/" + stage.scenarios()[s].name});
      flights_up_to.push_back(flights.size());
    }
  }
  outcome.guarded_flights = flights.size();

  // Every batch's costs come from one evaluator: this process's, or the MPI cluster's.
  LocalStageEvaluator local;
  StageEvaluator& evaluator = settings.evaluator ? *settings.evaluator : local;
  std::vector<std::unique_ptr<objectives::StageObjective>> objectives;
  auto last_save = std::chrono::steady_clock::now();
  for (std::size_t position = 0; position < stage_indices.size(); ++position) {
    const std::size_t index = stage_indices[position];
    const config::StageSpec& spec = job.stages[index];

    objectives.push_back(make_stage_objective(job, spec, outcome.gains, threads));
    const objectives::StageObjective& objective = *objectives.back();
    evaluator.begin_stage(index, objective);

    StageOutcome stage;
    stage.name = spec.name;
    stage.loops = spec.loops;
    stage.before = outcome.gains;
    for (const auto& s : objective.scenarios()) {
      stage.scenario_names.push_back(s.name);
      stage.scenario_weights.push_back(s.weight);
    }
    stage.cost_before = objective.cost(stage.before);
    stage.scenario_costs_before = objective.scenario_costs(stage.before);
    stage.metrics_before = objective.metrics(stage.before);
    // No regression (objectives/regression_guard.hpp): the stage's own flights are scored
    // from the costs the stage objective computes anyway; earlier stages' flights lazily.
    const auto stage_flights_begin =
        static_cast<std::ptrdiff_t>(position == 0 || flights_up_to.empty() ? 0 : flights_up_to[position - 1]);
    const auto stage_flights_end = static_cast<std::ptrdiff_t>(flights_up_to.empty() ? 0 : flights_up_to[position]);
    std::vector<double> own_references;
    for (auto f = flights.begin() + stage_flights_begin; f != flights.begin() + stage_flights_end; ++f)
      own_references.push_back(f->reference);
    const objectives::RegressionGuard guard(
        std::vector<objectives::GuardedFlight>(flights.begin(), flights.begin() + stage_flights_begin),
        job.no_regression_weight, threads);
    // Penalties are in units of the stage's own cost at its start.
    const double guard_scale = stage.cost_before;
    auto own_penalty = [&](std::span<const double> scenario_costs) {
      return own_references.empty() ? 0.0
                                    : objectives::regression_penalty(scenario_costs, own_references,
                                                                     job.no_regression_weight, guard_scale);
    };
    auto guarded_cost = [&](const objectives::LadrcGainSet& g, double stage_cost) {
      if (objective.constraint_violation(g) > 0.0) return stage_cost;
      return stage_cost + own_penalty(objective.scenario_costs(g)) + guard.penalty(g, guard_scale);
    };
    const double guarded_before = guarded_cost(stage.before, stage.cost_before);
    std::vector<double> flight_costs;

    std::vector<BatchRecord>& log = checkpoint.stage_batches[index];
    std::size_t replay_position = 0;
    const std::size_t replay_length = log.size();
    std::size_t evaluations = 0, live_batches = 0;
    // Lowest guarded cost so far: candidates whose stage cost misses it need no guard flights.
    double best = guarded_before;
    if (settings.progress)
      settings.progress->begin_stage(spec.name, static_cast<int>(position), static_cast<int>(stage_indices.size()),
                                     expected_evaluations(spec.optimizer));

    const optimizer::BatchObjective batch = [&](const Eigen::MatrixXd& points, std::span<double> costs) {
      const std::uint64_t hash = hash_points(points);
      const bool replaying = replay_position < replay_length;
      if (replaying) {
        const BatchRecord& record = log[replay_position];
        if (record.points_hash != hash || record.costs.size() != costs.size()) {
          throw ReplayMismatch("checkpoint does not match this run at stage " + spec.name + ", batch " +
                               std::to_string(replay_position) +
                               ": the job, a scenario file or the tool changed since it was written");
        }
        std::copy(record.costs.begin(), record.costs.end(), costs.begin());
      } else {
        if (g_stop_requested) {
          checkpoint.save(settings.out_dir);
          throw Interrupted("interrupted during stage " + spec.name + " after " + std::to_string(evaluations) +
                            " evaluations");
        }
        if (own_references.empty()) {
          evaluator.evaluate(objective, points, costs, {});
        } else {
          const std::size_t per_candidate = objective.scenarios().size();
          flight_costs.resize(costs.size() * per_candidate);
          evaluator.evaluate(objective, points, costs, flight_costs);
          for (std::size_t j = 0; j < costs.size(); ++j)
            costs[j] += own_penalty(std::span<const double>(flight_costs.data() + j * per_candidate, per_candidate));
        }
        guard.apply_to_batch(objective, points, costs, best, guard_scale);
        log.push_back({hash, std::vector<double>(costs.begin(), costs.end())});
        ++live_batches;
        const auto now = std::chrono::steady_clock::now();
        // Periodic checkpoints: every checkpoint_every batches, but not more than once a
        // second, so one-point NLopt batches do not turn into a write per evaluation.
        if (live_batches % static_cast<std::size_t>(job.checkpoint_every) == 0 &&
            now - last_save >= std::chrono::seconds(1)) {
          checkpoint.save(settings.out_dir);
          last_save = now;
        }
      }
      ++replay_position;
      evaluations += costs.size();
      for (double c : costs) best = std::min(best, c);
      if (settings.progress) settings.progress->batch(evaluations, best, replaying);
    };

    const optimizer::Problem problem(stage_box(spec), batch, job.name + "/" + spec.name);
    optimizer::OptimizerOptions options = spec.optimizer;
    // Each stage draws its own random streams from the job seed.
    options.seed = stage_seed(job.seed, index);
    if (settings.progress) {
      const std::size_t total = options.stop.max_iterations;
      options.stop.on_iteration = [&settings, total](std::size_t completed) {
        settings.progress->iteration(completed, total);
      };
    }
    stage.seed = options.seed;
    try {
      stage.summary = optimizer::minimize(problem, options);
    } catch (const std::invalid_argument& e) {
      throw config::InputError(job.source + ": stage " + spec.name + ": " + e.what());
    }

    const objectives::LadrcGainSet candidate = objective.gains_at(stage.summary.best_x);
    const double candidate_cost = objective.cost(candidate);
    stage.improved = guarded_cost(candidate, candidate_cost) < guarded_before;
    stage.after = stage.improved ? candidate : stage.before;
    stage.cost_after = stage.improved ? candidate_cost : stage.cost_before;
    stage.scenario_costs_after = objective.scenario_costs(stage.after);
    stage.metrics_after = objective.metrics(stage.after);
    outcome.gains = stage.after;
    for (control::Loop l : spec.loops) outcome.tuned_by[control::loop_index(l)] = spec.name;
    outcome.evaluations += stage.summary.evaluations;
    if (settings.progress) {
      settings.progress->end_stage({{"stage", spec.name},
                                    {"cost_before", stage.cost_before},
                                    {"cost_after", stage.cost_after},
                                    {"evaluations", stage.summary.evaluations},
                                    {"stop_reason", optimizer::to_string(stage.summary.stop_reason)},
                                    {"improved", stage.improved}});
    }
    outcome.stages.push_back(std::move(stage));
    checkpoint.save(settings.out_dir);
    last_save = std::chrono::steady_clock::now();
  }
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
  checkpoint.complete = true;
  checkpoint.save(settings.out_dir);
  outcome.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace ladrc::tuning
