#pragma once
// Batch evaluators: how the points of one batch are spread over the machine.
//
// As in pagmo's problem / algorithm / batch-fitness-evaluator split, parallelism lives here
// and nowhere else: an algorithm hands a batch to Problem::objective and gets costs back.
// A per-point function plus an evaluator makes such a batch objective
// (make_batch_objective). The per-point function must be safe to call concurrently for the
// OpenMP evaluator (the rollouts of this project are: each call owns its state).
//
// Costs depend only on the point, never on which thread computed it, so a run's result is
// independent of the thread count.
//
// Exceptions: the OpenMP evaluator is parallel::parallel_for, which keeps them inside the
// OpenMP region and rethrows the lowest-index failing point's after it (the lowest index, not
// the first in time, so the error reported is deterministic too).

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include <Eigen/Core>

#include "optimizer/problem.hpp"

namespace ladrc::optimizer {

// Cost of one point in user coordinates.
using PointObjective = std::function<double(std::span<const double> x)>;

class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  // Writes f(column j of points) into costs[j] for every j; costs.size() == points.cols().
  virtual void evaluate(const PointObjective& f, const Eigen::MatrixXd& points, std::span<double> costs) const = 0;
  virtual std::string name() const = 0;
  // Threads it runs on (1 for serial), for provenance.
  virtual int threads() const = 0;
};

// Evaluates in index order on the calling thread.
class SerialEvaluator final : public BatchEvaluator {
 public:
  void evaluate(const PointObjective& f, const Eigen::MatrixXd& points, std::span<double> costs) const override;
  std::string name() const override { return "serial"; }
  int threads() const override { return 1; }
};

// parallel::parallel_for over the points (schedule(dynamic, 1): rollouts stop early on
// divergence, so costs of one batch are very uneven); a batch of one point runs on the
// calling thread.
class OpenMpEvaluator final : public BatchEvaluator {
 public:
  // threads == 0: OpenMP's default (omp_get_max_threads()). Throws std::invalid_argument if < 0.
  explicit OpenMpEvaluator(int threads = 0);
  void evaluate(const PointObjective& f, const Eigen::MatrixXd& points, std::span<double> costs) const override;
  std::string name() const override { return "openmp"; }
  int threads() const override { return threads_; }

 private:
  int threads_;
};

// A batch objective that evaluates `f` with `evaluator`. Throws std::invalid_argument if
// either is empty.
BatchObjective make_batch_objective(PointObjective f, std::shared_ptr<const BatchEvaluator> evaluator);

}  // namespace ladrc::optimizer
