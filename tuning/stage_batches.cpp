#include "tuning/stage_batches.hpp"

#include <algorithm>

#include "output/progress.hpp"
#include "tuning/tuner.hpp"

namespace ladrc::tuning {

StageBatches::StageBatches(const StageContext& context, std::vector<BatchRecord>& log, double start_cost)
    : context_(context), replay_(log, context.name), best_(start_cost) {}

optimizer::BatchObjective StageBatches::objective() {
  return [this](const Eigen::MatrixXd& points, std::span<double> costs) { evaluate(points, costs); };
}

void StageBatches::evaluate(const Eigen::MatrixXd& points, std::span<double> costs) {
  const bool replayed = replay_.replay(points, costs);
  if (!replayed) fly(points, costs);
  evaluations_ += costs.size();
  for (double c : costs) best_ = std::min(best_, c);
  if (context_.progress) context_.progress->batch(evaluations_, best_, replayed);
}

void StageBatches::fly(const Eigen::MatrixXd& points, std::span<double> costs) {
  if (g_stop_requested) {
    context_.checkpoints.save();
    throw Interrupted("interrupted during stage " + context_.name + " after " + std::to_string(evaluations_) +
                      " evaluations");
  }
  if (context_.guard.needs_flight_costs()) {
    flight_costs_.resize(costs.size() * context_.objective.scenarios().size());
    context_.evaluator.evaluate(context_.objective, points, costs, flight_costs_);
  } else {
    flight_costs_.clear();
    context_.evaluator.evaluate(context_.objective, points, costs, {});
  }
  context_.guard.apply_to_batch(points, costs, flight_costs_, best_);
  replay_.record(points, costs);
  context_.checkpoints.after_live_batch(++live_batches_);
}

}  // namespace ladrc::tuning
