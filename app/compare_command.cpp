// `ladrc-tune compare [JOB.json] --optimizers hpso,pso,... --seeds K --budget N
//  [--stage S] [--target COST] [--out DIR] [--threads N]`: every optimiser on the same
// stage objective, budget and seeds; writes compare.md, compare.json, convergence.csv and,
// with gnuplot, convergence.png. `--problem F [--dim D] [--shift S]` compares on a standard
// test function instead, with the same outputs.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/commands.hpp"
#include "app/thread_option.hpp"
#include "compare/bench_optimizers.hpp"
#include "compare/convergence_axis.hpp"
#include "compare/optimizer_comparison.hpp"
#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "optimizer/batch_evaluator.hpp"
#include "optimizer/enums.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "optimizer/test_functions.hpp"
#include "output/atomic_file.hpp"
#include "output/directory_lock.hpp"
#include "output/file_set.hpp"
#include "output/gnuplot.hpp"
#include "output/number_format.hpp"
#include "output/output_directory.hpp"
#include "tuning/stage_setup.hpp"

namespace ladrc::app {
namespace {

struct CompareOptions {
  std::string job;
  std::string optimizers = "hpso,pso,sd,nlopt:GN_CRS2_LM";
  int seeds = 5;
  long long budget = 10000;
  std::string stage;
  std::string problem;  // a standard test function instead of a job
  int dim = 10;
  long long shift = 0;  // 0 = unshifted
  double target = std::numeric_limits<double>::quiet_NaN();
  std::string out = "compare";
  int threads = 0;
  bool quiet = false;
};

std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) throw config::InputError("--optimizers: empty name in \"" + list + "\"");
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw config::InputError("--optimizers: \"" + name + "\" listed twice");
    names.push_back(name);
  }
  if (names.empty()) throw config::InputError("--optimizers: give at least one optimiser");
  return names;
}

std::string cell(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// Early costs can be divergence penalties (1e6) next to final costs of order one: show the
// last decade of improvement, on a log axis only when the curves span more than that.

int run(const CompareOptions& o) {
  if (o.seeds < 1 || o.seeds > 1000)
    throw config::InputError("--seeds: must be in [1, 1000], got " + std::to_string(o.seeds));
  if (o.budget < 1 || o.budget > 100000000)
    throw config::InputError("--budget: must be in [1, 1e8], got " + std::to_string(o.budget));
  check_threads(o.threads);
  if (!std::isnan(o.target) && !std::isfinite(o.target)) throw config::InputError("--target: must be finite");
  const std::vector<std::string> names = split_names(o.optimizers);
  // The problem: one stage of a job, or a standard test function (--problem).
  std::optional<config::Job> job;
  std::optional<optimizer::TestProblem> test_problem;
  std::unique_ptr<objectives::StageObjective> objective;
  std::optional<optimizer::Problem> problem;
  optimizer::OptimizerOptions base;  // the job stage's optimiser settings, or the defaults
  std::string title, label;
  std::size_t index = 0;
  int threads = o.threads;
  if (!o.problem.empty()) {
    if (!o.job.empty()) throw config::InputError("--problem: give either a job file or --problem, not both");
    if (!o.stage.empty()) throw config::InputError("--stage: only with a job file, not with --problem");
    const auto function = optimizer::parse_test_function(o.problem);
    if (!function) {
      std::string known;
      for (const std::string& n : optimizer::test_function_names()) known += " " + n;
      throw config::InputError("--problem " + o.problem + ": unknown test function (known:" + known + ")");
    }
    if (o.dim < 1 || o.dim > 1000)
      throw config::InputError("--dim: must be in [1, 1000], got " + std::to_string(o.dim));
    if (o.shift < 0) throw config::InputError("--shift: must be >= 0, got " + std::to_string(o.shift));
    try {
      test_problem.emplace(
          *function, static_cast<std::size_t>(o.dim),
          o.shift > 0 ? std::optional<std::uint64_t>(static_cast<std::uint64_t>(o.shift)) : std::nullopt);
    } catch (const std::invalid_argument& e) {
      throw config::InputError(std::string("--dim: ") + e.what());
    }
    title = "problem `" + test_problem->name() + "`";
    label = test_problem->name();
  } else {
    job = o.job.empty() ? config::builtin_job() : config::load_job(o.job);
    if (!o.stage.empty()) {
      const auto it = std::find_if(job->stages.begin(), job->stages.end(),
                                   [&](const config::StageSpec& s) { return s.name == o.stage; });
      if (it == job->stages.end()) {
        std::string stage_names;
        for (const config::StageSpec& s : job->stages) stage_names += " " + s.name;
        throw config::InputError("--stage " + o.stage + ": no such stage in " + job->source + "; stages are" +
                                 stage_names);
      }
      index = static_cast<std::size_t>(it - job->stages.begin());
    }
    base = job->stages[index].optimizer;
    title = "stage `" + job->stages[index].name + "` of " + job->source;
    label = "stage " + job->stages[index].name;
    if (threads == 0) threads = job->threads;
  }
  // Every optimiser's options, checked before anything runs or is written.
  std::vector<optimizer::OptimizerOptions> options;
  for (const std::string& name : names) {
    optimizer::OptimizerOptions opt = base;
    opt.name = name;
    opt.stop.budget = static_cast<std::size_t>(o.budget);
    opt.stop.iterations = 0;  // the budget is what every method gets
    opt.stop.target = -std::numeric_limits<double>::infinity();
    const optimizer::OptionIssues issues = compare::validate_bench_optimizer(opt);
    if (!issues.empty()) {
      std::string known;
      for (const std::string& n : compare::bench_optimizer_names()) known += " " + n;
      throw config::InputError("--optimizers " + name + ": " + optimizer::join(issues) + " (known:" + known + ")");
    }
    options.push_back(opt);
  }
  // Every file compare writes, checked before the work: one that is not ours (a symlink, a
  // device, a directory) is refused now, not renamed over after the runs.
  const std::vector<std::string> set_names{"compare.json", "convergence.csv", "convergence.gp", "convergence.png",
                                           "compare.md"};
  output::check_file_set(o.out, set_names, "--out");
  output::prepare_output_directory(o.out, "--out");
  const output::DirectoryLock lock(o.out, "--out");
  output::remove_stale_generations(o.out, set_names);

  if (test_problem) {
    problem.emplace(test_problem->make_problem(std::make_shared<optimizer::OpenMpEvaluator>(threads)));
  } else {
    const config::StageSpec& stage = job->stages[index];
    objective = tuning::make_stage_objective(*job, stage, job->initial_gains, threads);
    const objectives::StageObjective* stage_objective = objective.get();
    problem.emplace(
        tuning::stage_box(stage),
        [stage_objective](const Eigen::MatrixXd& points, std::span<double> costs) {
          stage_objective->evaluate(points, costs);
        },
        job->name + "/" + stage.name);
  }
  std::vector<compare::ComparisonRun> runs;
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (int k = 0; k < o.seeds; ++k) {
      optimizer::OptimizerOptions opt = options[i];
      // A job's runs draw their seeds as its stages do (job seed + k); a test problem's
      // runs use seeds 1..K, as `optimize --seed`.
      opt.seed = job ? tuning::stage_seed(job->seed + static_cast<std::uint64_t>(k), index)
                     : static_cast<std::uint64_t>(k + 1);
      // The options passed validation: an invalid_argument now is the method refusing this
      // problem (NLopt's INVALID_ARGS, e.g. LN_NEWUOA in one dimension), bad input as in optimize.
      std::optional<optimizer::Summary> result;
      try {
        result = compare::minimize_bench_optimizer(*problem, opt);
      } catch (const std::invalid_argument& e) {
        throw config::InputError("--optimizers " + names[i] + ": " + e.what());
      }
      const optimizer::Summary& summary = *result;
      runs.push_back(compare::make_run(names[i], opt.seed, summary));
      if (!o.quiet) {
        std::fprintf(stderr, "%-28s seed %d: best %.6g after %zu evaluations (%.1f s)\n", names[i].c_str(), k,
                     summary.best_cost, summary.evaluations, summary.wall_seconds);
      }
    }
  }

  // Default target: the median of every run's final cost, so that the evaluations-to-target
  // column separates the methods that get there from those that do not.
  std::vector<double> finals;
  for (const compare::ComparisonRun& r : runs) finals.push_back(r.best_cost);
  const double target = std::isnan(o.target) ? compare::median(finals) : o.target;
  const std::vector<compare::OptimizerStats> stats = compare::summarise(runs, names, target);
  std::vector<double> grid;
  const auto curves = compare::median_convergence(runs, names, static_cast<std::size_t>(o.budget), 50, grid);

  config::Json runs_json = config::Json::array();
  for (const compare::ComparisonRun& r : runs) {
    config::Json conv = config::Json::array();
    for (const auto& [e, c] : r.convergence) conv.push_back({e, c});
    runs_json.push_back({{"optimizer", r.optimizer},
                         {"seed", r.seed},
                         {"best_cost", r.best_cost},
                         {"evaluations", r.evaluations},
                         {"wall_seconds", r.wall_seconds},
                         {"stop_reason", r.stop_reason},
                         {"best_x", r.best_x},
                         {"local_searches", r.local_searches},
                         {"local_evaluations", r.local_evaluations},
                         {"convergence", conv}});
  }
  config::Json stats_json = config::Json::array();
  for (const compare::OptimizerStats& s : stats) {
    stats_json.push_back(
        {{"optimizer", s.optimizer},
         {"median", s.median},
         {"best", s.best},
         {"worst", s.worst},
         {"median_wall_seconds", s.median_wall_seconds},
         {"reached_target", s.reached},
         {"runs", s.runs},
         {"median_evaluations_to_target",
          s.median_evaluations_to_target < 0 ? config::Json(nullptr) : config::Json(s.median_evaluations_to_target)}});
  }
  config::Json report = {{"budget", o.budget}, {"seeds", o.seeds},         {"threads", threads},
                         {"target", target},   {"statistics", stats_json}, {"runs", runs_json}};
  if (job) {
    report["job"] = job->source;
    report["stage"] = job->stages[index].name;
  } else {
    report["problem"] = test_problem->name();
    report["function"] = optimizer::to_string(test_problem->function());
    report["dim"] = o.dim;
    report["shift"] = o.shift > 0 ? config::Json(o.shift) : config::Json(nullptr);
  }

  std::string csv = "evaluations";
  for (const std::string& n : names) csv += "," + n;
  csv += "\n";
  for (std::size_t g = 0; g < grid.size(); ++g) {
    output::append_number(csv, grid[g]);
    for (const auto& curve : curves) {
      csv += ",";
      if (std::isfinite(curve[g])) output::append_number(csv, curve[g]);
    }
    csv += "\n";
  }

  std::ostringstream md;
  md << "# Optimisers on " << title << "\n\n"
     << "Budget " << o.budget << " evaluations per run, " << o.seeds << " seeds, target " << cell(target)
     << (std::isnan(o.target) ? " (median of all final costs)" : "") << ".\n\n"
     << "| optimiser | median | best | worst | reached target | median evaluations to target | median wall [s] |\n"
     << "| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const compare::OptimizerStats& s : stats) {
    md << "| " << s.optimizer << " | " << cell(s.median) << " | " << cell(s.best) << " | " << cell(s.worst) << " | "
       << s.reached << "/" << s.runs << " | "
       << (s.median_evaluations_to_target < 0 ? std::string("-") : cell(s.median_evaluations_to_target, "%.0f"))
       << " | " << cell(s.median_wall_seconds, "%.2f") << " |\n";
  }

  // The files land as a set (output/file_set.hpp): gnuplot draws into the set's generation,
  // a directory only this run writes into, before it is committed.
  output::StagedFileSet set(o.out, set_names);
  set.write({"compare.json", report.dump(2) + "\n"});
  set.write({"convergence.csv", csv});
  bool plotted = false;
  std::string not_plotted = "gnuplot was not found";
  if (output::gnuplot_available("gnuplot", nullptr)) {
    std::ostringstream gp;
    // gnuplot runs in --out, so the script names its files relative to it.
    gp << "set terminal pngcairo size 1000,560 noenhanced\nset output 'convergence.png'\n"
       << "set datafile separator ','\nset grid\nset key outside right top\n"
       << compare::convergence_y_axis(curves) << "set title 'Median best cost over " << o.seeds << " seeds, " << label
       << "'\n"
       << "set xlabel 'evaluations'\nset ylabel 'best cost'\nplot ";
    for (std::size_t i = 0; i < names.size(); ++i) {
      gp << (i ? ", " : "") << "'convergence.csv' using 1:" << i + 2 << " with lines lw 2 lc " << i % 8 + 1 << " dt "
         << i / 8 + 1 << " title '" << names[i] << "'";
    }
    gp << "\n";
    set.write({"convergence.gp", gp.str()});
    const output::PlotRun run = output::run_gnuplot("gnuplot", set.path(), "convergence.gp", "convergence.png", "");
    plotted = run.drawn;
    not_plotted = run.message;
    if (plotted) set.adopt("convergence.png");
  }
  md << "\n"
     << (plotted ? "![convergence](convergence.png)\n"
                 : not_plotted + ": no convergence plot; the curves are in convergence.csv.\n");
  set.write({"compare.md", md.str()});
  set.commit();
  if (!o.quiet) std::cout << md.str();
  return config::kExitSuccess;
}

}  // namespace

void add_compare_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* sub = root.add_subcommand("compare", "Compare optimisers on one stage of a job at equal budget over seeds");
  sub->add_option("job", options->job, "Job file; omitted: the built-in paper job");
  sub->add_option("--optimizers", options->optimizers,
                  std::string("Comma-separated: hpso, pso, sd, nlopt:NAME[+LOCAL]") +
                      (compare::have_pagmo() ? ", pagmo:pso|pso_gen|cmaes|sade|de1220" : ""));
  sub->add_option("--seeds", options->seeds, "Runs per optimiser (default 5)");
  sub->add_option("--budget", options->budget, "Evaluations per run (default 10000)");
  sub->add_option("--stage", options->stage, "Stage to compare on (default: the first)");
  sub->add_option(
      "--problem", options->problem, "Compare on a standard test function instead of a job: " + [] {
        std::string n;
        for (const std::string& f : optimizer::test_function_names()) n += (n.empty() ? "" : ", ") + f;
        return n;
      }());
  sub->add_option("--dim", options->dim, "Dimension of --problem (default 10)");
  sub->add_option("--shift", options->shift,
                  "Shift seed of --problem's optimum, as optimize --shift (default 0 = none)");
  sub->add_option("--target", options->target, "Cost target for evaluations-to-target (default: median final cost)");
  sub->add_option("--out", options->out, "Output directory (default ./compare)");
  sub->add_option("--threads", options->threads, "Threads (default: the job's)");
  sub->add_flag("--quiet", options->quiet, "Print nothing");
  sub->callback([options, &exit_code] { exit_code = run(*options); });
}

}  // namespace ladrc::app
