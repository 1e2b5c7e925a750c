// The pagmo peers' module (ladrc-tune-pagmo.so): the only code that includes pagmo2, loaded
// by pagmo_loader.cpp when a pagmo: optimiser is first checked or run (pagmo_module.hpp).
#include "optimizer/pagmo/pagmo_adapter.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "optimizer/counted_objective.hpp"
#include "optimizer/pagmo/pagmo_module.hpp"
#include "optimizer/random_stream.hpp"
#include "optimizer/run_recorder.hpp"

namespace ladrc::optimizer {
namespace {

// Unwinds pagmo's evolve() once a stopping criterion is met (pagmo has no way to stop a
// run between two fitness calls). Never escapes minimize_pagmo.
struct StopRun {
  StopReason reason;
};

// What the pagmo problem object points to: one run's counter, recorder and open history
// block. pagmo copies the problem freely (population, algorithm), so the problem holds a
// pointer to this and the run owns it.
struct RunState {
  RunState(const Problem& problem, const StoppingCriteria& stop_in, std::size_t per_iteration_in)
      : objective(problem, stop_in.budget),
        recorder(stop_in, objective),
        stop(stop_in),
        per_iteration(per_iteration_in) {}

  CountedObjective objective;
  RunRecorder recorder;
  StoppingCriteria stop;
  std::size_t per_iteration;
  std::vector<double> block;  // costs of the current (unfinished) iteration

  // Closes the open block as an iteration if it has any points; returns its stop verdict.
  std::optional<StopReason> flush() {
    if (block.empty()) return std::nullopt;
    auto why = recorder.end_iteration(block);
    block.clear();
    return why;
  }

  // Books the costs of evaluated points; throws StopRun when a criterion is met.
  void book(std::span<const double> costs) {
    for (double c : costs) {
      block.push_back(c);
      if (c <= stop.target) {
        flush();
        throw StopRun{StopReason::kTargetReached};
      }
      if (block.size() >= per_iteration) {
        if (auto why = flush()) throw StopRun{*why};
      }
    }
    if (objective.exhausted()) {
      flush();
      throw StopRun{StopReason::kMaxEvaluations};
    }
  }

  // Evaluates n points of `dvs` (pagmo's flat, point-major layout) as one batch.
  pagmo::vector_double evaluate(const pagmo::vector_double& dvs) {
    const std::size_t d = objective.dim();
    const std::size_t n = dvs.size() / d;
    Eigen::MatrixXd points(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(n));
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < d; ++i) {
        const double u = dvs[j * d + i];
        // pagmo keeps its points in the box; a NaN would be pagmo's bug, not a cost.
        if (!std::isfinite(u)) throw std::logic_error("pagmo proposed a non-finite point");
        // Rounding in pagmo's bound corrections can land a hair outside [0,1].
        points(Eigen::Index(i), Eigen::Index(j)) = std::clamp(u, 0.0, 1.0);
      }
    }
    pagmo::vector_double costs(n, kNonFinitePenalty);
    if (objective.exhausted()) throw StopRun{StopReason::kMaxEvaluations};
    const std::size_t evaluated = objective.evaluate(points, costs);
    book(std::span<const double>(costs.data(), evaluated));
    return costs;
  }
};

// The user-defined problem pagmo optimises: the unit box and our counted objective.
class UnitBoxProblem {
 public:
  UnitBoxProblem() = default;  // pagmo requires it; never evaluated
  explicit UnitBoxProblem(RunState* state) : state_(state) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return state().evaluate(x); }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const { return state().evaluate(dvs); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const std::size_t d = state_ ? state_->objective.dim() : 1;
    return {pagmo::vector_double(d, 0.0), pagmo::vector_double(d, 1.0)};
  }
  // The run state is not safe to share between threads; pagmo must not parallelise over it
  // (parallelism is the batch objective's business).
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
  std::string get_name() const { return "ladrc unit-box problem"; }

 private:
  RunState& state() const {
    if (!state_) throw std::logic_error("pagmo adapter: default-constructed problem evaluated");
    return *state_;
  }
  RunState* state_ = nullptr;
};

pagmo::algorithm make_algorithm(const std::string& name, unsigned generations, unsigned seed) {
  if (name == "pso") return pagmo::algorithm(pagmo::pso(generations, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed));
  if (name == "pso_gen") {
    pagmo::pso_gen a(generations, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed);
    a.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
    return pagmo::algorithm(a);
  }
  if (name == "cmaes") {
    return pagmo::algorithm(
        pagmo::cmaes(generations, -1, -1, -1, -1, 0.5, 1e-6, 1e-6, false, /*force_bounds=*/true, seed));
  }
  if (name == "sade") return pagmo::algorithm(pagmo::sade(generations, 2u, 1u, 1e-6, 1e-6, false, seed));
  if (name == "de1220") {
    return pagmo::algorithm(
        pagmo::de1220(generations, pagmo::de1220_statics<void>::allowed_variants, 1u, 1e-6, 1e-6, false, seed));
  }
  throw std::logic_error("pagmo adapter: unknown algorithm " + name);  // validated before
}

// Generations to ask pagmo for: enough to reach every limit that is set, so that the
// adapter (not pagmo's generation count) ends the run. Iteration 0 is the initial
// population, so stop.iterations allows stop.iterations - 1 generations.
unsigned generations_for(const StoppingCriteria& stop, std::size_t population) {
  std::size_t g = std::numeric_limits<unsigned>::max();
  if (stop.iterations > 0) g = std::min(g, stop.iterations - 1);
  if (stop.budget > 0) g = std::min(g, stop.budget / population + 1);
  return unsigned(g);
}

// minimize_pagmo's body, called through the module's entry point by the loader
// (pagmo_loader.cpp), which has validated the options and the stopping criteria.
Summary run_pagmo(const Problem& problem, const PagmoOptions& options, const StoppingCriteria& stop,
                  std::uint64_t seed) {
  RandomStream seeds(seed, 0, 0, StreamPurpose::kPagmoSeed);
  const auto population_seed = static_cast<unsigned>(seeds.next() >> 32);
  const auto algorithm_seed = static_cast<unsigned>(seeds.next() >> 32);

  RunState state(problem, stop, options.population);
  StopReason reason = StopReason::kMaxIterations;
  std::string message;
  try {
    const pagmo::problem p{UnitBoxProblem(&state)};
    // The initial population as one batch (member_bfe calls batch_fitness).
    pagmo::population pop(p, pagmo::bfe(pagmo::member_bfe{}), pagmo::population::size_type(options.population),
                          population_seed);
    const unsigned generations = generations_for(stop, options.population);
    pagmo::algorithm algorithm = make_algorithm(options.algorithm, generations, algorithm_seed);
    algorithm.evolve(pop);
    // evolve() returned by itself: it ran every generation, or stopped on its tolerances.
    if (auto why = state.flush()) {
      reason = *why;
    } else if (stop.iterations > 0 && state.recorder.iterations() >= stop.iterations) {
      reason = StopReason::kMaxIterations;
    } else {
      reason = StopReason::kConverged;
      message = "pagmo's " + options.algorithm + " stopped on its own tolerances (population flat to 1e-6)";
    }
  } catch (const StopRun& s) {
    reason = s.reason;
  }
  return state.recorder.finish(options.canonical_name(), reason, message);
}

constexpr PagmoModule kModule{kPagmoModuleAbi, kPagmoModuleBuild, &run_pagmo};

}  // namespace
}  // namespace ladrc::optimizer

// The module's one exported symbol (pagmo_module.hpp); everything else in it is hidden.
extern "C" __attribute__((visibility("default"))) const ladrc::optimizer::PagmoModule* ladrc_pagmo_module() {
  return &ladrc::optimizer::kModule;
}
