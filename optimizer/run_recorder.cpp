#include "optimizer/run_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "optimizer/option_issue.hpp"

namespace ladrc::optimizer {

RunRecorder::RunRecorder(const StoppingCriteria& stop, const CountedObjective& objective)
    : stop_(stop), objective_(objective), start_(std::chrono::steady_clock::now()) {}

double RunRecorder::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool RunRecorder::target_reached() const { return objective_.has_best() && objective_.best_cost() <= stop_.target; }

double RunRecorder::progress() const {
  double p = 0.0;
  if (stop_.iterations > 1) {
    p = std::max(p, double(iterations_) / double(stop_.iterations - 1));
  }
  if (stop_.budget > 0) {
    p = std::max(p, double(objective_.evaluations()) / double(stop_.budget));
  }
  return std::min(p, 1.0);
}

std::optional<StopReason> RunRecorder::end_iteration(std::span<const double> iteration_costs) {
  double mean = objective_.best_cost();
  if (!iteration_costs.empty()) {
    // Plain left-to-right sum: the order is fixed, so the mean is bit-reproducible.
    mean = std::accumulate(iteration_costs.begin(), iteration_costs.end(), 0.0) / double(iteration_costs.size());
  }
  return end_iteration_with_mean(mean);
}

std::optional<StopReason> RunRecorder::end_iteration_with_mean(double mean_cost) {
  const double best = objective_.best_cost();
  history_.push_back({iterations_, objective_.evaluations(), best, mean_cost, elapsed_seconds()});
  ++iterations_;
  if (stop_.on_iteration) stop_.on_iteration(iterations_);

  if (have_last_best_) {
    const double threshold = stop_.stall_tolerance * std::max(1.0, std::abs(last_best_));
    if (last_best_ - best > threshold) {
      stalled_for_ = 0;
    } else {
      ++stalled_for_;
    }
  }
  last_best_ = best;
  have_last_best_ = true;

  if (target_reached()) return StopReason::kTargetReached;
  if (objective_.exhausted()) return StopReason::kMaxEvaluations;
  if (stop_.iterations > 0 && iterations_ >= stop_.iterations) return StopReason::kMaxIterations;
  if (stop_.stall_iterations > 0 && stalled_for_ >= stop_.stall_iterations) return StopReason::kStalled;
  return std::nullopt;
}

std::string RunRecorder::default_message(StopReason reason) const {
  switch (reason) {
    case StopReason::kMaxIterations:
      return std::to_string(iterations_) + " iterations";
    case StopReason::kMaxEvaluations:
      return "budget of " + std::to_string(stop_.budget) + " evaluations spent";
    case StopReason::kTargetReached:
      return "best cost <= target " + issue_value(stop_.target);
    case StopReason::kStalled:
      return "no improvement > " + issue_value(stop_.stall_tolerance) + " (relative) for " +
             std::to_string(stop_.stall_iterations) + " iterations";
    case StopReason::kConverged:
      return "converged";
    case StopReason::kFailure:
      return "failure";
  }
  return {};
}

Summary RunRecorder::finish(std::string optimizer, StopReason reason, std::string message) const {
  Summary summary;
  summary.optimizer = std::move(optimizer);
  summary.stop_reason = reason;
  summary.message = message.empty() ? default_message(reason) : std::move(message);
  summary.evaluations = objective_.evaluations();
  summary.iterations = iterations_;
  summary.best_x = objective_.best_user();
  summary.best_cost = objective_.best_cost();
  summary.history = history_;
  summary.wall_seconds = elapsed_seconds();
  return summary;
}

}  // namespace ladrc::optimizer
