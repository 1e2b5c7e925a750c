#pragma once
// NLopt's algorithms on the same problem, box and budget as pso/hpso (the `nlopt:<NAME>`
// optimisers).
//
// Names are NLopt's own enum names without the NLOPT_ prefix, any case: `nlopt:GN_CRS2_LM`,
// `nlopt:GN_ISRES`, `nlopt:GN_DIRECT_L`, `nlopt:LN_BOBYQA`, `nlopt:LN_SBPLX`, ... A local
// (sub-)optimiser follows a '+': `nlopt:G_MLSL_LDS+LN_BOBYQA`, `nlopt:AUGLAG+LN_SBPLX`. The
// algorithms that need one (G_MLSL, G_MLSL_LDS, AUGLAG, AUGLAG_EQ) get LN_BOBYQA if none is
// given; GN_MLSL*/GD_MLSL* and LN_/LD_AUGLAG* accept one too. Names NLopt reports as "NOT
// COMPILED" in this build are refused, and so is LN_NEWUOA_BOUND (it can hang inside NLopt
// 2.7.1 where no force_stop reaches it, stevengj/nlopt#117; LN_BOBYQA is its bounded peer).
//
// NLopt runs on [0,1]^d (the normalised box) and calls back one point at a time; each call
// goes through the same CountedObjective as the swarm, so it counts one evaluation and is
// checked against the box (the point is clamped to [0,1] first, since some NLopt methods
// overshoot a bound by rounding). Derivative-based algorithms (LD_*, GD_*) get a forward
// finite-difference gradient: the point and its d neighbours as one batch of d + 1
// evaluations (when fewer than d + 1 are left, the point alone is evaluated and the run
// stops). maxeval is the remaining budget; the callback also refuses to evaluate past
// the budget and forces a stop, so the budget holds whatever NLopt counts internally. A
// non-finite point proposed by NLopt is never evaluated: the run stops with kFailure.
// The starting point is uniform random from the seed; the seed also seeds NLopt's own
// generator (nlopt_srand: process-global, so do not run two NLopt optimisations at once).
//
// Exceptions thrown by the objective never cross NLopt's C callback: they are caught,
// NLopt is told to force-stop, and the exception is rethrown from minimize_nlopt.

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

struct NloptOptions {
  // NLopt enum name without NLOPT_ (e.g. "GN_CRS2_LM"). CRS2 as the default: a robust
  // derivative-free global method that respects the box.
  std::string algorithm = "GN_CRS2_LM";
  // Local optimiser for MLSL / AUGLAG variants; empty = LN_BOBYQA where one is required.
  std::string local_algorithm;
  // NLopt has no iterations of its own; this many evaluations make one history record and
  // one "iteration" for stop iterations and stall_iterations (100 = one Table 2 swarm, so the
  // default limits match pso/hpso).
  std::size_t evaluations_per_iteration = 100;
  // NLopt's own relative tolerances on x and f; 0 = off, so that, like the swarm, a run
  // ends on its budget, iterations, target or stall.
  double xtol_rel = 0.0;
  double ftol_rel = 0.0;
  // Tolerances of each local run in MLSL / AUGLAG. NLopt's MLSL needs some: without them a
  // single local run would take the whole budget.
  double local_xtol_rel = 1e-6;
  double local_ftol_rel = 1e-10;
  // Population for CRS2, ISRES, ESCH, MLSL; 0 = NLopt's default.
  std::size_t population = 0;
  // Forward-difference step (unit coordinates) for derivative-based algorithms.
  double fd_step = 1e-7;

  OptionIssues validate() const;
  // "nlopt:GN_CRS2_LM" or "nlopt:G_MLSL_LDS+LN_BOBYQA" (the local optimiser actually used).
  std::string canonical_name() const;
};

// True if `spec` starts with "nlopt:".
bool is_nlopt_spec(std::string_view spec);
// Fills options.algorithm / local_algorithm from "nlopt:NAME[+LOCAL]" (upper-cased).
// Returns false with `error` set if the spec is malformed; names are checked by validate().
bool parse_nlopt_spec(std::string_view spec, NloptOptions& options, std::string& error);
// Every algorithm name this NLopt build knows and has compiled in.
std::vector<std::string> nlopt_algorithm_names();

// Throws std::invalid_argument listing every issue if the options are invalid; rethrows
// whatever the objective threw. If NLopt fails before a single evaluation (so there is no
// best point), throws std::invalid_argument for NLOPT_INVALID_ARGS (e.g. LN_NEWUOA in one
// dimension) and std::runtime_error otherwise (e.g. OUT_OF_MEMORY).
Summary minimize_nlopt(const Problem& problem, const NloptOptions& options, const StoppingCriteria& stop,
                       std::uint64_t seed);

}  // namespace ladrc::optimizer
