#pragma once
// Steepest descent in normalised coordinates: the local half of the paper's hybrid
// (section 3.2, step 3) and, restarted from random points, the `sd` optimiser.
//
// One iteration from x (cost f):
//   1. Finite-difference gradient g, all its points evaluated as ONE batch (so it runs in
//      parallel): central (2d points) or forward (d points), step h in unit coordinates,
//      shortened one-sidedly at a wall so that no point leaves [0,1]^d.
//   2. Projected direction: components that point out of the box at a wall are zeroed;
//      d = -g_p / |g_p|. The direction is unit length, so the step t is a distance in the
//      unit box and Table 2's initial step l = 1.0 means "up to the whole box width".
//   3. Backtracking (Armijo) line search on the projected path y(t) = clamp(x + t d):
//      accept the first t = t0, t0 b, t0 b^2, ... with f(y) <= f + armijo g.(y - x).
//      t0 is l on the first iteration, then min(l, t_accepted / b) (one step longer than
//      last time), which saves most of the halvings near a minimum.
// It stops on: descent_iterations, |g_p| <= gradient_tolerance, no acceptable step within
// max_backtracks halvings (or the step shrank below step_tolerance), a relative decrease
// below cost_tolerance, the target cost, or a budget too small for the next gradient.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "optimizer/counted_objective.hpp"
#include "optimizer/enums.hpp"
#include "optimizer/option_issue.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/stopping.hpp"
#include "optimizer/summary.hpp"

namespace ladrc::optimizer {

struct SteepestDescentOptions {
  // Table 2: initial step size l = 1.0, in normalised coordinates (box width = 1).
  double initial_step = 1.0;
  // Descent iterations per run. Steepest descent zig-zags in narrow valleys, so more than a
  // few tens rarely pay for their gradients inside a swarm; a run that still improves is
  // resumed by the next improvement of the global best.
  std::size_t descent_iterations = 20;
  // Central differences: the O(h^2) error keeps the direction usable near a minimum where
  // forward differences (O(h)) point wrong; costs 2d instead of d evaluations.
  GradientScheme gradient = GradientScheme::kCentral;
  // FD step in unit coordinates: about cbrt(machine eps) for central differences, so that
  // truncation and rounding errors balance for a cost of order one.
  double fd_step = 1e-6;
  // Armijo sufficient-decrease constant (the textbook 1e-4: accept nearly any decrease).
  double armijo = 1e-4;
  // Step shrink factor per backtrack.
  double backtrack = 0.5;
  // 30 halvings take l = 1 down to 1e-9: below that a step is lost in FD noise.
  std::size_t max_backtracks = 30;
  // Stop when the projected gradient norm (unit coordinates) is at most this.
  double gradient_tolerance = 1e-12;
  // Stop when a trial step is shorter than this (unit coordinates).
  double step_tolerance = 1e-14;
  // Stop when an accepted step decreases the cost by less than this * max(1, |f|). 0 = off.
  double cost_tolerance = 0.0;
  // Step growth: when the first trial step of an iteration is accepted, try up to this many
  // longer steps (each 1/backtrack times the last, capped at initial_step) along the same
  // direction while each still decreases the cost, keeping the best. A start that was too
  // short then costs a few line points instead of a new gradient. 0 = off (plain Armijo).
  std::size_t descent_expansions = 0;

  OptionIssues validate() const;
};

struct DescentResult {
  Eigen::VectorXd x;  // final point, unit coordinates
  double cost = 0.0;  // its cost
  std::size_t iterations = 0;
  std::size_t evaluations = 0;                     // gradient and line points spent
  double last_step = 0.0;                          // length of the last accepted step (0: none accepted)
  StopReason reason = StopReason::kMaxIterations;  // kConverged covers every tolerance
  std::string message;
};

// Per-call limits and starting step of one descent (the options are per optimiser).
struct DescentLimits {
  // Stop as soon as the cost is <= this.
  double target_cost = -std::numeric_limits<double>::infinity();
  // The first iteration's trial step; 0 = options.initial_step (and it is capped there), so
  // a caller refining the same region again can start from the step length that worked
  // last time (DescentResult::last_step).
  double first_step = 0.0;
  // At most this many evaluations for this descent (a gradient that does not fit is not
  // started, as at the budget); 0 = only the objective's budget.
  std::size_t max_evaluations = 0;
};

// Descends from `x` (unit coordinates, cost already known, not re-evaluated). All
// evaluations go through `objective` (budget, box check).
DescentResult descend(CountedObjective& objective, const Eigen::VectorXd& x, double cost,
                      const SteepestDescentOptions& options, const DescentLimits& limits = {});

// The `sd` optimiser: multi-start steepest descent. Iteration k starts from a uniform
// random point keyed by (seed, k) and descends; the history's mean_cost is that start's
// final cost. Throws std::invalid_argument listing every issue if options are invalid.
Summary minimize_steepest_descent(const Problem& problem, const SteepestDescentOptions& options,
                                  const StoppingCriteria& stop, std::uint64_t seed);

}  // namespace ladrc::optimizer
