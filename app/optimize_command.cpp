// `ladrc-tune optimize`: run one optimiser on a standard test problem and print its
// summary, so that optimisers can be benchmarked (and their determinism checked) without
// a quadrotor in the loop.
//
//   ladrc-tune optimize --problem rastrigin --dim 10 --optimizer hpso --budget 50000
//                       --seed 1 --threads 2 --json

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/thread_option.hpp"
#include "compare/bench_optimizers.hpp"
#include "config/input_error.hpp"
#include "optimizer/batch_evaluator.hpp"
#include "optimizer/enums.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "optimizer/test_functions.hpp"

namespace ladrc::app {
namespace {

namespace opt = ladrc::optimizer;

// Limits that keep a run inside memory. The finite-difference gradient of hpso/sd is one
// batch of 2 d points of d coordinates (and the objective gets a user-coordinate copy), and
// NLopt's BOBYQA/NEWUOA models are O(d^2) too: d = 1000 needs ~32 MB for a gradient, d = 10^5
// would need 320 GB. The swarm holds several d x swarm_size matrices.
constexpr std::uint64_t kMaxDim = 1000;
constexpr std::uint64_t kMaxSwarmTimesDim = 10'000'000;  // ~80 MB per swarm matrix

// Integer options arrive as text and are parsed here: CLI11 saturates an overflowing
// "99999999999999999999999" to 2^63 - 1 without a word, and wraps "-1" for unsigned types.
struct OptimizeArgs {
  std::string problem;
  std::string dim_text = "10";
  std::string optimizer = "hpso";
  std::string budget_text = "0";  // 0 = no budget
  std::string seed_text = "1";
  std::string threads_text = "0";         // 0 = OpenMP default (all cores)
  std::optional<std::string> shift_text;  // absent = no shift
  std::optional<std::string> swarm_size_text;
  std::optional<std::string> iterations_text;
  std::optional<double> target;
  std::optional<std::string> stall_text;
  bool json = false;

  // Parsed from the texts above by run_optimize.
  std::uint64_t dim = 10;
  std::uint64_t budget = 0;
  std::uint64_t seed = 1;
  std::uint64_t threads = 0;
  std::optional<std::uint64_t> shift;
  std::optional<std::uint64_t> swarm_size;
  std::optional<std::uint64_t> iterations;
  std::optional<std::uint64_t> stall;
};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The CLI flag a validation field came from, so that the error names what the user typed.
std::string flag_for(const std::string& field) {
  if (field.rfind("pso.swarm_size", 0) == 0) return "--swarm-size";
  if (field.rfind("stop.iterations", 0) == 0) return "--iterations";
  if (field.rfind("stop.budget", 0) == 0) return "--budget";
  if (field.rfind("stop.target", 0) == 0) return "--target";
  if (field.rfind("stop.stall", 0) == 0) return "--stall";
  return "--optimizer";
}

// A decimal integer in [lo, hi], all of `text` (no sign, no exponent, no trailing junk);
// anything else is an InputError naming the flag, the rule and the text.
std::uint64_t parse_integer(const std::string& text, const char* flag, std::uint64_t lo, std::uint64_t hi,
                            const char* note = "") {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value < lo || value > hi) {
    throw config::InputError(std::string(flag) + ": must be an integer in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "]" + note + ", got \"" + text + "\"");
  }
  return value;
}

constexpr std::uint64_t kU64Max = std::numeric_limits<std::uint64_t>::max();

void parse_integers(OptimizeArgs& a) {
  a.seed = parse_integer(a.seed_text, "--seed", 0, kU64Max);
  if (a.shift_text) a.shift = parse_integer(*a.shift_text, "--shift", 0, kU64Max);
  a.dim = parse_integer(a.dim_text, "--dim", 1, kMaxDim,
                        " (the finite-difference gradient is a batch of 2 dim points of dim coordinates)");
  a.budget = parse_integer(a.budget_text, "--budget", 0, kU64Max, " (0 = no budget)");
  a.threads =
      parse_integer(a.threads_text, "--threads", 0, static_cast<std::uint64_t>(kMaxThreads), " (0 = all cores)");
  if (a.swarm_size_text) {
    a.swarm_size = parse_integer(*a.swarm_size_text, "--swarm-size", 0, kMaxSwarmTimesDim);
    if (*a.swarm_size * a.dim > kMaxSwarmTimesDim) {
      throw config::InputError("--swarm-size: swarm size x dim must be <= " + std::to_string(kMaxSwarmTimesDim) +
                               " (memory), got " + std::to_string(*a.swarm_size) + " x " + std::to_string(a.dim));
    }
  }
  if (a.iterations_text) a.iterations = parse_integer(*a.iterations_text, "--iterations", 0, kU64Max, " (0 = none)");
  if (a.stall_text) a.stall = parse_integer(*a.stall_text, "--stall", 0, kU64Max, " (0 = off)");
}

opt::OptimizerOptions build_options(const OptimizeArgs& a) {
  opt::OptimizerOptions o;
  o.name = a.optimizer;
  o.seed = a.seed;
  o.stop.budget = a.budget;
  // With a budget and no --iterations the budget is the binding limit, as a benchmark of
  // optimisers at equal budget expects; without one, Table 2's 100 iterations apply.
  if (a.iterations) {
    o.stop.iterations = *a.iterations;
  } else if (o.stop.budget > 0) {
    o.stop.iterations = 0;
  }
  if (a.swarm_size) o.pso.swarm_size = *a.swarm_size;
  if (a.target) o.stop.target = *a.target;
  if (a.stall) o.stop.stall_iterations = *a.stall;

  const opt::OptionIssues issues = compare::validate_bench_optimizer(o);
  if (!issues.empty()) {
    std::string message;
    for (const auto& issue : issues) {
      message += (message.empty() ? "" : "; ") + flag_for(issue.field) + ": " + opt::to_string(issue);
    }
    throw config::InputError(message);
  }
  return o;
}

nlohmann::json summary_json(const opt::Summary& s, const OptimizeArgs& a, const opt::TestProblem& problem,
                            int threads) {
  nlohmann::json history = nlohmann::json::array();
  for (const auto& h : s.history) {
    history.push_back({{"iteration", h.iteration},
                       {"evaluations", h.evaluations},
                       {"best_cost", h.best_cost},
                       {"mean_cost", h.mean_cost},
                       {"wall_seconds", h.wall_seconds}});
  }
  // nlohmann writes doubles in shortest round-trip form: parsing best_x back gives the same
  // bits, which is what a 1-thread vs 2-thread comparison needs.
  return {{"problem", problem.name()},
          {"function", opt::to_string(problem.function())},
          {"dim", problem.dim()},
          {"shift", a.shift ? nlohmann::json(*a.shift) : nlohmann::json(nullptr)},
          {"minimizer", problem.minimizer()},
          {"optimizer", s.optimizer},
          {"seed", a.seed},
          {"threads", threads},
          {"budget", a.budget},
          {"best_cost", s.best_cost},
          {"best_x", s.best_x},
          {"evaluations", s.evaluations},
          {"iterations", s.iterations},
          {"stop_reason", opt::to_string(s.stop_reason)},
          {"message", s.message},
          {"local_searches", s.local_searches},
          {"local_improvements", s.local_improvements},
          {"local_evaluations", s.local_evaluations},
          {"wall_seconds", s.wall_seconds},
          {"history", history}};
}

int run_optimize(OptimizeArgs a) {
  const auto function = opt::parse_test_function(a.problem);
  if (!function) {
    throw config::InputError("--problem: unknown problem \"" + a.problem + "\" (expected one of " +
                             joined(opt::test_function_names()) + ")");
  }
  parse_integers(a);
  const opt::OptimizerOptions options = build_options(a);

  std::optional<opt::TestProblem> problem;
  try {
    problem.emplace(*function, std::size_t(a.dim), a.shift);
  } catch (const std::invalid_argument& e) {
    throw config::InputError(std::string("--dim: ") + e.what());
  }
  auto evaluator = std::make_shared<opt::OpenMpEvaluator>(int(a.threads));
  const opt::Problem p = problem->make_problem(evaluator);
  // The options are valid (build_options); an invalid_argument now is the method refusing
  // this problem (NLopt's INVALID_ARGS, e.g. LN_NEWUOA in one dimension): bad input.
  std::optional<opt::Summary> result;
  try {
    result = compare::minimize_bench_optimizer(p, options);
  } catch (const std::invalid_argument& e) {
    throw config::InputError(std::string("--optimizer: ") + e.what());
  }
  const opt::Summary& summary = *result;

  if (a.json) {
    std::cout << summary_json(summary, a, *problem, evaluator->threads()).dump(2) << "\n";
  } else {
    std::cout << problem->name() << " on " << evaluator->threads() << " thread(s), seed " << a.seed << "\n"
              << summary.brief_report() << "best x:";
    char number[32];
    for (double x : summary.best_x) {
      std::snprintf(number, sizeof number, " %.17g", x);
      std::cout << number;
    }
    std::cout << "\n";
  }
  return config::kExitSuccess;
}

}  // namespace

void add_optimize_command(CLI::App& root, int& exit_code) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* sub = root.add_subcommand(
      "optimize", "Run an optimiser on a standard test problem (benchmark the optimisers without a quadrotor)");
  sub->add_option("--problem", a->problem, "Test function: " + joined(opt::test_function_names()))->required();
  sub->add_option("--dim", a->dim_text, "Dimension, 1 to " + std::to_string(kMaxDim) + " (default 10)")
      ->type_name("INT");
  sub->add_option("--optimizer", a->optimizer,
                  std::string("pso, hpso (default), sd or nlopt:<NAME>[+<LOCAL>], e.g. nlopt:GN_CRS2_LM") +
                      (compare::have_pagmo() ? ", or pagmo:pso|pso_gen|cmaes|sade|de1220" : ""));
  sub->add_option("--budget", a->budget_text, "Evaluation budget, never exceeded (default 0 = none)")->type_name("INT");
  sub->add_option("--seed", a->seed_text, "Random seed (default 1); same seed => same best_x on any thread count")
      ->type_name("UINT64");
  sub->add_option("--threads", a->threads_text, "OpenMP threads for batch evaluation (default 0 = all cores)")
      ->type_name("INT");
  sub->add_option("--shift", a->shift_text,
                  "Move the optimum to a point drawn from the central half of the box with this seed")
      ->type_name("UINT64");
  sub->add_option("--swarm-size", a->swarm_size_text, "PSO/HPSO swarm size (default 100, Table 2)")->type_name("INT");
  sub->add_option("--iterations", a->iterations_text,
                  "Iteration limit, 0 = none (default 100, Table 2; none when --budget is given)")
      ->type_name("INT");
  sub->add_option("--target", a->target, "Stop once the best cost is <= this");
  sub->add_option("--stall", a->stall_text, "Stop after this many iterations without improvement (default 0 = off)")
      ->type_name("INT");
  sub->add_flag("--json", a->json, "Print the summary as JSON");
  sub->callback([a, &exit_code] { exit_code = run_optimize(*a); });
}

}  // namespace ladrc::app
