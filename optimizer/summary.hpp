#pragma once
// What every optimiser returns (after Ceres' Solver::Summary): why it stopped, what it
// spent, what it found, and how it got there.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "optimizer/enums.hpp"

namespace ladrc::optimizer {

struct IterationRecord {
  std::size_t iteration = 0;    // 0-based outer iteration (see stopping.hpp)
  std::size_t evaluations = 0;  // cumulative evaluations at the end of this iteration
  double best_cost = 0.0;       // best cost found so far
  double mean_cost = 0.0;       // mean cost of the points evaluated in this iteration
  double wall_seconds = 0.0;    // since the start of the run
};

struct Summary {
  std::string optimizer;  // canonical name, e.g. "hpso" or "nlopt:G_MLSL_LDS+LN_BOBYQA"
  StopReason stop_reason = StopReason::kFailure;
  std::string message;          // human-readable detail of the stop
  std::size_t evaluations = 0;  // objective evaluations, all kinds (never > the budget)
  std::size_t iterations = 0;   // outer iterations completed
  std::vector<double> best_x;   // best point, user coordinates
  double best_cost = std::numeric_limits<double>::infinity();
  std::vector<IterationRecord> history;
  double wall_seconds = 0.0;
  // Steepest-descent refinements run (hpso: one per improved global best; sd: one per start)
  // and how many of them improved on their starting cost.
  std::size_t local_searches = 0;
  std::size_t local_improvements = 0;
  // Evaluations those refinements spent (gradients and line points), part of `evaluations`.
  std::size_t local_evaluations = 0;

  // One line per fact, e.g. for a terminal:
  //   hpso: stalled (no improvement > 0 for 20 iterations)
  //   best cost 1.2e-12 after 10234 evaluations in 103 iterations (0.41 s)
  std::string brief_report() const;
};

}  // namespace ladrc::optimizer
