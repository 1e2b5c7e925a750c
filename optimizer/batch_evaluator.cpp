#include "optimizer/batch_evaluator.hpp"

#include <stdexcept>

#include "parallel/parallel_for.hpp"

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

OpenMpEvaluator::OpenMpEvaluator(int threads) : threads_(parallel::thread_count(threads)) {
  if (threads < 0)
    throw std::invalid_argument("openmp evaluator: threads must be >= 0, got " + std::to_string(threads));
}

void OpenMpEvaluator::evaluate(const PointObjective& f, const Eigen::MatrixXd& points, std::span<double> costs) const {
  check_sizes(points, costs);
  parallel::parallel_for(std::size_t(points.cols()), threads_,
                         [&](std::size_t j) { costs[j] = f(column(points, Eigen::Index(j))); });
}

BatchObjective make_batch_objective(PointObjective f, std::shared_ptr<const BatchEvaluator> evaluator) {
  if (!f) throw std::invalid_argument("make_batch_objective: point objective is empty");
  if (!evaluator) throw std::invalid_argument("make_batch_objective: evaluator is null");
  return [f = std::move(f), evaluator = std::move(evaluator)](const Eigen::MatrixXd& points, std::span<double> costs) {
    evaluator->evaluate(f, points, costs);
  };
}

}  // namespace ladrc::optimizer
