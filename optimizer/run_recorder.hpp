#pragma once
// Book-keeping every optimiser shares: the per-iteration history, the wall clock and the
// stopping tests of StoppingCriteria, so that "stalled" or "budget spent" means exactly the
// same thing for pso, hpso, sd and NLopt.

#include <chrono>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "optimizer/counted_objective.hpp"
#include "optimizer/stopping.hpp"
#include "optimizer/summary.hpp"

namespace ladrc::optimizer {

class RunRecorder {
 public:
  RunRecorder(const StoppingCriteria& stop, const CountedObjective& objective);

  // Closes one outer iteration whose points had the given costs (their mean goes into the
  // history; empty = mean of nothing, recorded as the best). Returns the first stopping
  // criterion met, in the order target, budget, iterations, stall.
  std::optional<StopReason> end_iteration(std::span<const double> iteration_costs);
  // Same, with the mean given directly.
  std::optional<StopReason> end_iteration_with_mean(double mean_cost);

  // Fraction of the run used so far, in [0, 1]: the larger of iterations / stop.iterations
  // and evaluations / stop.budget over the limits that are set. Drives schedules (PSO
  // inertia) so that they end on time whichever limit binds.
  double progress() const;
  std::size_t iterations() const { return iterations_; }
  double elapsed_seconds() const;
  bool target_reached() const;

  // The summary of the run so far, with the given stop reason and a message describing it
  // (an empty message is filled in from the reason).
  Summary finish(std::string optimizer, StopReason reason, std::string message = {}) const;

 private:
  std::string default_message(StopReason reason) const;

  StoppingCriteria stop_;
  const CountedObjective& objective_;
  std::chrono::steady_clock::time_point start_;
  std::size_t iterations_ = 0;
  std::size_t stalled_for_ = 0;
  double last_best_ = 0.0;
  bool have_last_best_ = false;
  std::vector<IterationRecord> history_;
};

}  // namespace ladrc::optimizer
