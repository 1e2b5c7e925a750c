#pragma once
// The single door through which every algorithm evaluates the problem.
//
// It (1) takes points in normalised coordinates and checks that each lies in [0,1]^d (a
// point outside is a bug in the algorithm: std::logic_error, never silently clamped),
// (2) maps them to user coordinates, (3) enforces the evaluation budget by truncating a
// batch to what is left, (4) replaces non-finite costs by kNonFinitePenalty so that no
// algorithm ever compares NaNs, and (5) keeps the best point ever evaluated, so a Summary's
// best is the true best whatever the algorithm did with it.

#include <cstddef>
#include <limits>
#include <span>

#include <Eigen/Core>

#include "optimizer/problem.hpp"

namespace ladrc::optimizer {

// Cost given to a NaN or infinite objective value. Large enough to lose to any real cost;
// small enough that a swarm's sum (history mean) and a finite difference stay finite.
inline constexpr double kNonFinitePenalty = 1.0e100;

class CountedObjective {
 public:
  // max_evaluations == 0: no budget.
  CountedObjective(const Problem& problem, std::size_t max_evaluations);

  std::size_t dim() const { return problem_.dim(); }
  std::size_t evaluations() const { return evaluations_; }
  // Evaluations left; SIZE_MAX without a budget.
  std::size_t remaining() const;
  bool exhausted() const { return remaining() == 0; }

  // Evaluates the first min(unit_points.cols(), remaining()) columns and writes their costs
  // to the front of `costs` (costs.size() >= unit_points.cols()); returns how many were
  // evaluated. Exceptions from the objective propagate (they are already outside any
  // parallel region).
  std::size_t evaluate(const Eigen::MatrixXd& unit_points, std::span<double> costs);
  // One point; returns false (and evaluates nothing) if the budget is spent.
  bool evaluate_one(const Eigen::VectorXd& unit_point, double& cost);

  bool has_best() const { return evaluations_ > 0; }
  const Eigen::VectorXd& best_unit() const { return best_unit_; }
  double best_cost() const { return best_cost_; }
  // Best point in user coordinates (empty before the first evaluation).
  std::vector<double> best_user() const;

  const Problem& problem() const { return problem_; }

 private:
  const Problem& problem_;
  std::size_t max_evaluations_;
  std::size_t evaluations_ = 0;
  Eigen::VectorXd best_unit_;
  double best_cost_ = std::numeric_limits<double>::infinity();
};

}  // namespace ladrc::optimizer
