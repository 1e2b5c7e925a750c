#pragma once
// Stopping criteria shared by every optimiser. A run stops at the first criterion met.
//
// "Iteration" is each method's outer cycle: one swarm generation for pso/hpso (the initial
// swarm is iteration 0), one start for sd, one block of NloptOptions::evaluations_per_iteration
// evaluations for NLopt. The evaluation budget is the comparable one across methods.

#include <cstddef>
#include <functional>
#include <limits>

#include "optimizer/option_issue.hpp"

namespace ladrc::optimizer {

struct StoppingCriteria {
  // Field names are the keys of a job's "optimizer" object (docs/jobs.md), so a validation
  // issue names the key the user wrote.
  //
  // Iteration limit; Table 2 of the paper: 100 iterations. 0 = no iteration limit (then
  // budget must be set).
  std::size_t iterations = 100;
  // Evaluation budget, never exceeded (the last batch is truncated). Every objective
  // evaluation counts, including finite-difference and line-search points. 0 = no budget.
  std::size_t budget = 0;
  // Target cost: stop as soon as the best cost is <= this. -inf = never.
  double target = -std::numeric_limits<double>::infinity();
  // Stop after this many consecutive iterations in which the best cost improved by no more
  // than stall_tolerance * max(1, |best|). 0 = off.
  std::size_t stall_iterations = 0;
  // Relative improvement below which an iteration counts as stalled; 0 = only an exactly
  // unchanged best is a stall.
  double stall_tolerance = 0.0;
  // Not a criterion: told the number of iterations completed after each one, so that a
  // caller (the tuner's progress line) can show iteration k of `iterations`. May be empty.
  std::function<void(std::size_t completed_iterations)> on_iteration;

  OptionIssues validate() const {
    OptionIssues issues;
    if (iterations == 0 && budget == 0) {
      issues.push_back({"iterations", "0", "iterations or budget must be > 0, else the run never ends"});
    }
    if (target != target) issues.push_back({"target", "nan", "must not be NaN"});
    if (!(stall_tolerance >= 0.0) || stall_tolerance == std::numeric_limits<double>::infinity()) {
      issues.push_back({"stall_tolerance", issue_value(stall_tolerance), "must be finite and >= 0"});
    }
    return issues;
  }
};

}  // namespace ladrc::optimizer
