#include "optimizer/bounds_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "optimizer/option_issue.hpp"

namespace ladrc::optimizer {

BoxScaling::BoxScaling(std::vector<double> lower, std::vector<double> upper, std::vector<Scaling> scaling)
    : lower_(std::move(lower)), upper_(std::move(upper)), scaling_(std::move(scaling)) {
  if (lower_.empty()) throw std::invalid_argument("box: dimension must be >= 1");
  if (lower_.size() != upper_.size() || lower_.size() != scaling_.size()) {
    throw std::invalid_argument("box: lower (" + std::to_string(lower_.size()) + "), upper (" +
                                std::to_string(upper_.size()) + ") and scaling (" + std::to_string(scaling_.size()) +
                                ") must have the same size");
  }
  for (std::size_t i = 0; i < lower_.size(); ++i) {
    const std::string where = "box dimension " + std::to_string(i) + ": ";
    if (!std::isfinite(lower_[i]) || !std::isfinite(upper_[i])) {
      throw std::invalid_argument(where + "bounds must be finite, got [" + issue_value(lower_[i]) + ", " +
                                  issue_value(upper_[i]) + "]");
    }
    if (!(lower_[i] < upper_[i])) {
      throw std::invalid_argument(where + "lower must be < upper, got [" + issue_value(lower_[i]) + ", " +
                                  issue_value(upper_[i]) + "]");
    }
    if (scaling_[i] == Scaling::kLog && !(lower_[i] > 0.0)) {
      throw std::invalid_argument(where + "log scaling requires lower > 0, got lower = " + issue_value(lower_[i]));
    }
  }
}

BoxScaling::BoxScaling(std::vector<double> lower, std::vector<double> upper)
    : BoxScaling(lower, std::move(upper), std::vector<Scaling>(lower.size(), Scaling::kLinear)) {}

double BoxScaling::to_user(std::size_t i, double u) const {
  u = std::clamp(u, 0.0, 1.0);
  double x = 0.0;
  if (scaling_[i] == Scaling::kLog) {
    x = lower_[i] * std::exp(u * std::log(upper_[i] / lower_[i]));
  } else {
    x = lower_[i] + u * (upper_[i] - lower_[i]);
  }
  return std::clamp(x, lower_[i], upper_[i]);
}

Eigen::VectorXd BoxScaling::to_user(const Eigen::Ref<const Eigen::VectorXd>& unit) const {
  Eigen::VectorXd out(dim());
  for (std::size_t i = 0; i < dim(); ++i) out[Eigen::Index(i)] = to_user(i, unit[Eigen::Index(i)]);
  return out;
}

Eigen::MatrixXd BoxScaling::to_user_columns(const Eigen::Ref<const Eigen::MatrixXd>& unit) const {
  Eigen::MatrixXd out(unit.rows(), unit.cols());
  for (Eigen::Index j = 0; j < unit.cols(); ++j) {
    for (std::size_t i = 0; i < dim(); ++i) out(Eigen::Index(i), j) = to_user(i, unit(Eigen::Index(i), j));
  }
  return out;
}

Eigen::VectorXd BoxScaling::to_unit(const Eigen::Ref<const Eigen::VectorXd>& user) const {
  Eigen::VectorXd out(dim());
  for (std::size_t i = 0; i < dim(); ++i) {
    const double x = std::clamp(user[Eigen::Index(i)], lower_[i], upper_[i]);
    double u = 0.0;
    if (scaling_[i] == Scaling::kLog) {
      u = std::log(x / lower_[i]) / std::log(upper_[i] / lower_[i]);
    } else {
      u = (x - lower_[i]) / (upper_[i] - lower_[i]);
    }
    out[Eigen::Index(i)] = std::clamp(u, 0.0, 1.0);
  }
  return out;
}

bool BoxScaling::contains(const Eigen::Ref<const Eigen::VectorXd>& user) const {
  if (std::size_t(user.size()) != dim()) return false;
  for (std::size_t i = 0; i < dim(); ++i) {
    const double x = user[Eigen::Index(i)];
    if (!(x >= lower_[i] && x <= upper_[i])) return false;
  }
  return true;
}

}  // namespace ladrc::optimizer
