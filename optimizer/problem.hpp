#pragma once
// A box-bounded minimisation problem: bounds (with scaling) plus a batch objective.
//
// The objective receives many points at once, one per column of a d x n matrix in USER
// coordinates, and writes one cost per column. Whether it evaluates them serially, on
// OpenMP threads or on MPI ranks is its own business (batch_evaluator.hpp builds such
// objectives from a per-point function); the algorithms only ever see this interface.
//
// Costs are minimised. An objective may return NaN or +-inf: the library replaces any
// non-finite cost by kNonFinitePenalty (counted_objective.hpp) before an algorithm sees it.

#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "optimizer/bounds_scaling.hpp"

namespace ladrc::optimizer {

// points: d x n, column j is one point in user coordinates; costs.size() == n.
using BatchObjective = std::function<void(const Eigen::MatrixXd& points, std::span<double> costs)>;

struct Problem {
  Problem(BoxScaling box_in, BatchObjective objective_in, std::string name_in = "problem")
      : box(std::move(box_in)), objective(std::move(objective_in)), name(std::move(name_in)) {
    if (!objective) throw std::invalid_argument("problem '" + name + "': objective is empty");
  }

  std::size_t dim() const { return box.dim(); }

  BoxScaling box;
  BatchObjective objective;
  std::string name;
};

}  // namespace ladrc::optimizer
