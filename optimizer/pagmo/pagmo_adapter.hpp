#pragma once
// pagmo2's single-objective algorithms as peers of pso/hpso on the same problem, box and
// budget (the `pagmo:<NAME>` optimisers of `ladrc-tune compare` and `optimize`).
//
// This adapter is its own library (ladrc::optimizer_pagmo), built only when CMake finds
// pagmo2: the core library never depends on it (DESIGN.md: pagmo2 is a bench peer). The
// names and options below need no pagmo2 (pagmo_options.cpp); minimize_pagmo runs pagmo2 in
// a module loaded on its first call, so a run that names no pagmo peer never loads libpagmo
// (pagmo_module.hpp: its load costs ~55 ms).
//
// Names: pagmo:pso, pagmo:pso_gen, pagmo:cmaes, pagmo:sade, pagmo:de1220, each with
// pagmo's own defaults except
//   - the number of generations, which is derived from the budget / iteration limit (the
//     run is cut at the budget, see below), and the seeds, derived from ours;
//   - cmaes runs with force_bounds = true: pagmo's default lets CMA-ES sample outside the
//     box, where a gain can be negative or past its log-scaled range.
// The population is PagmoOptions::population (100 = Table 2's swarm, so one pagmo
// generation costs what one swarm iteration costs).
//
// pagmo sees the normalised box [0,1]^d and every point goes through the same
// CountedObjective as our own algorithms (box check, non-finite penalty, best so far,
// budget). Batches: the initial population is always evaluated as one batch, and pso_gen
// evaluates each generation as one batch, through the problem's batch_fitness (pagmo's
// member_bfe), so the batch objective's evaluator (OpenMP) does the parallel work. In
// pagmo 2.18 pso, cmaes, sade and de1220 have no batch evaluation: they call fitness() one
// point at a time.
//
// Budget: pagmo cannot be told to stop mid-generation, so the adapter stops it: when the
// budget is spent (or the target met, or an iteration limit or stall reached) the fitness
// call that noticed it unwinds pagmo's evolve() with a private exception, and the run ends
// with the best point evaluated so far. The evaluation count therefore never exceeds the
// budget, and equals it unless pagmo stopped on its own tolerances first (cmaes, sade and
// de1220 stop when the population is flat to ftol = xtol = 1e-6: StopReason::kConverged).
// One "iteration" is `population` evaluations (a history record); iteration 0 is the
// initial population.
//
// Seeds: the population and the algorithm each get a 32-bit seed drawn from the stream
// keyed by (seed, StreamPurpose::kPagmoSeed); same seed => same result.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "optimizer/option_issue.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/stopping.hpp"
#include "optimizer/summary.hpp"

namespace ladrc::optimizer {

struct PagmoOptions {
  // pso, pso_gen, cmaes, sade or de1220.
  std::string algorithm = "pso_gen";
  // Individuals per generation: Table 2's swarm size by default. cmaes needs >= 5, sade and
  // de1220 >= 7 (their mutation draws distinct partners), pso and pso_gen >= 2.
  std::size_t population = 100;

  OptionIssues validate() const;
  std::string canonical_name() const { return "pagmo:" + algorithm; }
};

// True if `spec` starts with "pagmo:".
bool is_pagmo_spec(std::string_view spec);
// Fills options.algorithm from "pagmo:NAME" (lower-cased). Returns false with `error` set if
// the name is not one of pagmo_algorithm_names().
bool parse_pagmo_spec(std::string_view spec, PagmoOptions& options, std::string& error);
// The algorithm names accepted after "pagmo:".
std::vector<std::string> pagmo_algorithm_names();

// Loads the pagmo peers' module if it is not loaded yet (once per process). Returns "" when
// it is loaded, else why not, naming the module's path: a missing or foreign module is bad
// installation, reported before any run (compare::validate_bench_optimizer).
std::string pagmo_module_error();

// Throws std::invalid_argument listing every issue if options or stop are invalid, and
// std::runtime_error with pagmo_module_error() if the module cannot be loaded; rethrows
// whatever the objective threw.
Summary minimize_pagmo(const Problem& problem, const PagmoOptions& options, const StoppingCriteria& stop,
                       std::uint64_t seed);

}  // namespace ladrc::optimizer
