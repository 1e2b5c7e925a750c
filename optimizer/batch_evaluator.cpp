#include "optimizer/batch_evaluator.hpp"

#include <algorithm>
#include <exception>
#include <limits>
#include <stdexcept>
#include <vector>

#include <omp.h>

namespace ladrc::optimizer {
namespace {

void check_sizes(const Eigen::MatrixXd& points, std::span<double> costs) {
  if (std::size_t(points.cols()) != costs.size()) {
    throw std::invalid_argument("batch evaluator: " + std::to_string(points.cols()) + " points but " +
                                std::to_string(costs.size()) + " cost slots");
  }
}

std::span<const double> column(const Eigen::MatrixXd& points, Eigen::Index j) {
  // Eigen::MatrixXd is column-major, so a column is contiguous.
  return {points.data() + j * points.rows(), std::size_t(points.rows())};
}

}  // namespace

void SerialEvaluator::evaluate(const PointObjective& f, const Eigen::MatrixXd& points, std::span<double> costs) const {
  check_sizes(points, costs);
  for (Eigen::Index j = 0; j < points.cols(); ++j) costs[std::size_t(j)] = f(column(points, j));
}

OpenMpEvaluator::OpenMpEvaluator(int threads) : threads_(threads) {
  if (threads < 0)
    throw std::invalid_argument("openmp evaluator: threads must be >= 0, got " + std::to_string(threads));
  if (threads_ == 0) threads_ = omp_get_max_threads();
}

void OpenMpEvaluator::evaluate(const PointObjective& f, const Eigen::MatrixXd& points, std::span<double> costs) const {
  check_sizes(points, costs);
  const long n = long(points.cols());
  if (n <= 1) {
    // One point (a line-search trial, an NLopt call): waking a thread team costs more than
    // the point, and on a loaded machine much more.
    for (long j = 0; j < n; ++j) costs[std::size_t(j)] = f(column(points, j));
    return;
  }
  const int team = int(std::min<long>(threads_, n));
  std::exception_ptr failure;
  long failure_index = std::numeric_limits<long>::max();
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (long j = 0; j < n; ++j) {
    try {
      costs[std::size_t(j)] = f(column(points, j));
    } catch (...) {
#pragma omp critical(ladrc_optimizer_evaluator_failure)
      {
        if (j < failure_index) {
          failure_index = j;
          failure = std::current_exception();
        }
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
}

BatchObjective make_batch_objective(PointObjective f, std::shared_ptr<const BatchEvaluator> evaluator) {
  if (!f) throw std::invalid_argument("make_batch_objective: point objective is empty");
  if (!evaluator) throw std::invalid_argument("make_batch_objective: evaluator is null");
  return [f = std::move(f), evaluator = std::move(evaluator)](const Eigen::MatrixXd& points, std::span<double> costs) {
    evaluator->evaluate(f, points, costs);
  };
}

}  // namespace ladrc::optimizer
