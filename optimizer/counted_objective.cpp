#include "optimizer/counted_objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "optimizer/option_issue.hpp"

namespace ladrc::optimizer {

CountedObjective::CountedObjective(const Problem& problem, std::size_t max_evaluations)
    : problem_(problem), max_evaluations_(max_evaluations) {}

std::size_t CountedObjective::remaining() const {
  if (max_evaluations_ == 0) return std::numeric_limits<std::size_t>::max();
  return max_evaluations_ > evaluations_ ? max_evaluations_ - evaluations_ : 0;
}

std::size_t CountedObjective::evaluate(const Eigen::MatrixXd& unit_points, std::span<double> costs) {
  if (std::size_t(unit_points.rows()) != dim()) {
    throw std::logic_error("CountedObjective: points have " + std::to_string(unit_points.rows()) +
                           " rows, problem has dimension " + std::to_string(dim()));
  }
  if (costs.size() < std::size_t(unit_points.cols())) {
    throw std::logic_error("CountedObjective: fewer cost slots than points");
  }
  const std::size_t n = std::min(std::size_t(unit_points.cols()), remaining());
  if (n == 0) return 0;
  const auto block = unit_points.leftCols(Eigen::Index(n));
  for (Eigen::Index j = 0; j < block.cols(); ++j) {
    for (Eigen::Index i = 0; i < block.rows(); ++i) {
      const double u = block(i, j);
      if (!(u >= 0.0 && u <= 1.0)) {
        throw std::logic_error("CountedObjective: algorithm produced a point outside the unit box (dimension " +
                               std::to_string(i) + ", u = " + issue_value(u) + ")");
      }
    }
  }
  const Eigen::MatrixXd user = problem_.box.to_user_columns(block);
  const std::span<double> out = costs.first(n);
  problem_.objective(user, out);
  // Counted only once the objective has returned: a throwing batch leaves no half-counted
  // state behind (the run is aborted anyway).
  evaluations_ += n;
  for (std::size_t j = 0; j < n; ++j) {
    if (!std::isfinite(out[j])) out[j] = kNonFinitePenalty;
    if (out[j] < best_cost_) {
      best_cost_ = out[j];
      best_unit_ = block.col(Eigen::Index(j));
    }
  }
  return n;
}

bool CountedObjective::evaluate_one(const Eigen::VectorXd& unit_point, double& cost) {
  const Eigen::MatrixXd points = unit_point;  // d x 1
  return evaluate(points, std::span<double>(&cost, 1)) == 1;
}

std::vector<double> CountedObjective::best_user() const {
  if (!has_best()) return {};
  const Eigen::VectorXd x = problem_.box.to_user(best_unit_);
  return {x.data(), x.data() + x.size()};
}

}  // namespace ladrc::optimizer
