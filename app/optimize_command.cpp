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
#include "app/input_error.hpp"
#include "optimizer/batch_evaluator.hpp"
#include "optimizer/enums.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "optimizer/test_functions.hpp"

namespace ladrc::app {
namespace {

namespace opt = ladrc::optimizer;

struct OptimizeArgs {
  std::string problem;
  long long dim = 10;
  std::string optimizer = "hpso";
  long long budget = 0;  // 0 = no budget
  std::string seed_text = "1";
  long long threads = 0;  // 0 = OpenMP default (all cores)
  std::string shift_text;  // empty = no shift
  std::uint64_t seed = 1;
  std::optional<std::uint64_t> shift;
  std::optional<long long> swarm_size;
  std::optional<long long> iterations;
  std::optional<double> target;
  std::optional<long long> stall;
  bool json = false;
};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The CLI flag a validation field came from, so that the error names what the user typed.
std::string flag_for(const std::string& field) {
  if (field.rfind("pso.swarm_size", 0) == 0) return "--swarm-size";
  if (field.rfind("stop.max_iterations", 0) == 0) return "--iterations";
  if (field.rfind("stop.max_evaluations", 0) == 0) return "--budget";
  if (field.rfind("stop.target_cost", 0) == 0) return "--target";
  if (field.rfind("stop.stall", 0) == 0) return "--stall";
  return "--optimizer";
}

// Seeds are full 64-bit unsigned integers; CLI11 would wrap "-1" silently.
std::uint64_t parse_seed(const std::string& text, const char* flag) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) {
    throw InputError(std::string(flag) + ": must be an integer in [0, 18446744073709551615], got \"" + text + "\"");
  }
  return value;
}

std::size_t non_negative(long long value, const char* flag) {
  if (value < 0) throw InputError(std::string(flag) + ": must be >= 0, got " + std::to_string(value));
  return std::size_t(value);
}

opt::OptimizerOptions build_options(const OptimizeArgs& a) {
  opt::OptimizerOptions o;
  o.optimizer = a.optimizer;
  o.seed = a.seed;
  o.stop.max_evaluations = non_negative(a.budget, "--budget");
  // With a budget and no --iterations the budget is the binding limit, as a benchmark of
  // optimisers at equal budget expects; without one, Table 2's 100 iterations apply.
  if (a.iterations) {
    o.stop.max_iterations = non_negative(*a.iterations, "--iterations");
  } else if (o.stop.max_evaluations > 0) {
    o.stop.max_iterations = 0;
  }
  if (a.swarm_size) o.pso.swarm_size = non_negative(*a.swarm_size, "--swarm-size");
  if (a.target) o.stop.target_cost = *a.target;
  if (a.stall) o.stop.stall_iterations = non_negative(*a.stall, "--stall");

  const opt::OptionIssues issues = o.validate();
  if (!issues.empty()) {
    std::string message;
    for (const auto& issue : issues) {
      message += (message.empty() ? "" : "; ") + flag_for(issue.field) + ": " + opt::to_string(issue);
    }
    throw InputError(message);
  }
  return o;
}

nlohmann::json summary_json(const opt::Summary& s, const OptimizeArgs& a, const opt::TestProblem& problem, int threads) {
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
          {"wall_seconds", s.wall_seconds},
          {"history", history}};
}

int run_optimize(OptimizeArgs a) {
  a.seed = parse_seed(a.seed_text, "--seed");
  if (!a.shift_text.empty()) a.shift = parse_seed(a.shift_text, "--shift");
  const auto function = opt::parse_test_function(a.problem);
  if (!function) {
    throw InputError("--problem: unknown problem \"" + a.problem + "\" (expected one of " +
                     joined(opt::test_function_names()) + ")");
  }
  if (a.dim < 1 || a.dim > 100000) throw InputError("--dim: must be in [1, 100000], got " + std::to_string(a.dim));
  if (a.threads < 0 || a.threads > 4096) {
    throw InputError("--threads: must be in [0, 4096] (0 = all cores), got " + std::to_string(a.threads));
  }
  const opt::OptimizerOptions options = build_options(a);

  std::optional<opt::TestProblem> problem;
  try {
    problem.emplace(*function, std::size_t(a.dim), a.shift);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--dim: ") + e.what());
  }
  auto evaluator = std::make_shared<opt::OpenMpEvaluator>(int(a.threads));
  const opt::Problem p = problem->make_problem(evaluator);
  const opt::Summary summary = opt::minimize(p, options);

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
  return kExitSuccess;
}

}  // namespace

void add_optimize_command(CLI::App& root, int& exit_code) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* sub = root.add_subcommand(
      "optimize", "Run an optimiser on a standard test problem (benchmark the optimisers without a quadrotor)");
  sub->add_option("--problem", a->problem, "Test function: " + joined(opt::test_function_names()))->required();
  sub->add_option("--dim", a->dim, "Dimension (default 10)");
  sub->add_option("--optimizer", a->optimizer, "pso, hpso (default), sd or nlopt:<NAME>[+<LOCAL>], e.g. nlopt:GN_CRS2_LM");
  sub->add_option("--budget", a->budget, "Evaluation budget, never exceeded (default 0 = none)");
  sub->add_option("--seed", a->seed_text, "Random seed (default 1); same seed => same best_x on any thread count")
      ->type_name("UINT64");
  sub->add_option("--threads", a->threads, "OpenMP threads for batch evaluation (default 0 = all cores)");
  sub->add_option("--shift", a->shift_text, "Move the optimum to a point drawn from the central half of the box with this seed")
      ->type_name("UINT64");
  sub->add_option("--swarm-size", a->swarm_size, "PSO/HPSO swarm size (default 100, Table 2)");
  sub->add_option("--iterations", a->iterations,
                  "Iteration limit, 0 = none (default 100, Table 2; none when --budget is given)");
  sub->add_option("--target", a->target, "Stop once the best cost is <= this");
  sub->add_option("--stall", a->stall, "Stop after this many iterations without improvement (default 0 = off)");
  sub->add_flag("--json", a->json, "Print the summary as JSON");
  sub->callback([a, &exit_code] { exit_code = run_optimize(*a); });
}

}  // namespace ladrc::app
