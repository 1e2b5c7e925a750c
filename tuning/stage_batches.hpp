#pragma once
// The batch function the optimiser calls during one stage of a run. Each batch is either
//   replayed: the checkpoint's log of the stage still has batches (a resumed run), so the
//             optimiser, asking for the same points as before, gets the logged costs without
//             a flight (evaluation_log.hpp); or
//   flown live: unless a stop was requested (then the checkpoint is written and Interrupted
//             thrown), the StageEvaluator flies it, the StageGuard adds the no-regression
//             penalties, the costs are logged and the checkpoint is written now and then.
// Either way the costs count towards the stage's evaluations and best cost, and the
// progress line hears of them.

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "objectives/stage_objective.hpp"
#include "optimizer/problem.hpp"
#include "tuning/checkpoint.hpp"
#include "tuning/evaluation_log.hpp"
#include "tuning/stage_evaluator.hpp"
#include "tuning/stage_guard.hpp"

namespace ladrc::output {
class Progress;
}

namespace ladrc::tuning {

// What a stage's batches are flown, guarded and logged with; each must outlive the
// StageBatches.
struct StageContext {
  const std::string& name;
  const objectives::StageObjective& objective;
  StageEvaluator& evaluator;
  const StageGuard& guard;
  CheckpointWriter& checkpoints;
  output::Progress* progress = nullptr;  // none: no progress reported
};

class StageBatches {
 public:
  // `log`: the stage's log in the checkpoint, replayed first, then extended by every live
  // batch. `start_cost`: the guarded cost of the stage's starting gains, the best so far.
  StageBatches(const StageContext& context, std::vector<BatchRecord>& log, double start_cost);

  // The optimiser's batch objective; calls evaluate() on this object, which must outlive it.
  optimizer::BatchObjective objective();
  void evaluate(const Eigen::MatrixXd& points, std::span<double> costs);

 private:
  void fly(const Eigen::MatrixXd& points, std::span<double> costs);

  StageContext context_;
  BatchReplay replay_;
  double best_;                       // the lowest guarded cost so far
  std::size_t evaluations_ = 0;       // of this stage, replayed or live
  std::size_t live_batches_ = 0;      // of this stage
  std::vector<double> flight_costs_;  // of the current live batch, when the guard needs them
};

}  // namespace ladrc::tuning
