#pragma once
// The search box and its map to normalised coordinates.
//
// Every algorithm in optimizer/ works in the unit box [0,1]^d, so that one step size, one
// velocity clamp and one finite-difference step mean the same thing in every dimension,
// whether a gain spans 0.1..10 or 1..1000. Per dimension the map is linear,
//   x = lower + u (upper - lower),
// or logarithmic (for positive quantities spanning decades, such as bandwidths),
//   x = lower (upper / lower)^u,   requires lower > 0.
// Results are clamped to [lower, upper] so that rounding in exp/log can never hand the
// objective a point one ulp outside the user's box.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "optimizer/enums.hpp"

namespace ladrc::optimizer {

class BoxScaling {
 public:
  // Throws std::invalid_argument naming the dimension and values if the sizes differ, the
  // dimension is 0, a bound is not finite, lower >= upper, or log scaling has lower <= 0.
  BoxScaling(std::vector<double> lower, std::vector<double> upper, std::vector<Scaling> scaling);
  // All dimensions linear.
  BoxScaling(std::vector<double> lower, std::vector<double> upper);

  std::size_t dim() const { return lower_.size(); }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  const std::vector<Scaling>& scaling() const { return scaling_; }

  // u in [0,1]^d (each component is clamped into [0,1] first) -> user coordinates.
  Eigen::VectorXd to_user(const Eigen::Ref<const Eigen::VectorXd>& unit) const;
  // Maps every column of `unit` (d x n) to user coordinates.
  Eigen::MatrixXd to_user_columns(const Eigen::Ref<const Eigen::MatrixXd>& unit) const;
  // User coordinates -> [0,1]^d, clamped (a point outside the box maps to its projection).
  Eigen::VectorXd to_unit(const Eigen::Ref<const Eigen::VectorXd>& user) const;

  // True if every component lies in [lower, upper].
  bool contains(const Eigen::Ref<const Eigen::VectorXd>& user) const;

 private:
  double to_user(std::size_t i, double u) const;

  std::vector<double> lower_;
  std::vector<double> upper_;
  std::vector<Scaling> scaling_;
};

}  // namespace ladrc::optimizer
