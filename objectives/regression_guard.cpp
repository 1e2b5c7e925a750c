#include "objectives/regression_guard.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "parallel/parallel_for.hpp"

namespace ladrc::objectives {

double relative_regression(double cost, double reference) {
  // A flight the initial gains fly perfectly (no noise, starting on its reference) has a
  // reference of exactly 0: measure regressions against a tiny cost instead, and cap them,
  // so the penalty stays finite for any weight the job may set.
  constexpr double kSmallestReference = 1e-9, kLargestRegression = 1e9;
  return std::clamp(cost / std::max(reference, kSmallestReference) - 1.0, 0.0, kLargestRegression);
}

double regression_penalty(std::span<const double> costs, std::span<const double> references, double weight,
                          double scale) {
  if (costs.size() != references.size()) throw std::invalid_argument("regression_penalty: one reference per cost");
  double excess = 0.0;
  for (std::size_t i = 0; i < costs.size(); ++i) excess += relative_regression(costs[i], references[i]);
  return weight * scale * excess;
}

RegressionGuard::RegressionGuard(std::vector<GuardedFlight> flights, double weight, int threads)
    : flights_(std::move(flights)), weight_(weight), threads_(parallel::thread_count(threads)) {
  if (!std::isfinite(weight) || weight < 0.0)
    throw std::invalid_argument("regression guard weight must be finite and >= 0");
  for (const GuardedFlight& f : flights_) {
    if (f.objective == nullptr || f.scenario >= f.objective->scenarios().size())
      throw std::invalid_argument("regression guard flight " + f.label + " names no scenario");
  }
}

std::vector<double> RegressionGuard::flight_costs(const LadrcGainSet& gains) const {
  std::vector<double> costs;
  costs.reserve(flights_.size());
  for (const GuardedFlight& f : flights_) costs.push_back(f.objective->scenario_cost(gains, f.scenario));
  return costs;
}

double RegressionGuard::penalty(const LadrcGainSet& gains, double scale) const {
  if (!enabled()) return 0.0;
  const std::vector<double> costs = flight_costs(gains);
  double excess = 0.0;
  for (std::size_t i = 0; i < flights_.size(); ++i) excess += relative_regression(costs[i], flights_[i].reference);
  return weight_ * scale * excess;
}

double RegressionGuard::parallel_penalty(const LadrcGainSet& gains, double scale) const {
  std::vector<double> excess(flights_.size(), 0.0);
  parallel::parallel_for(flights_.size(), threads_, [&](std::size_t task) {
    const GuardedFlight& f = flights_[task];
    excess[task] = relative_regression(f.objective->scenario_cost(gains, f.scenario), f.reference);
  });
  // Summed in flight order after the loop, so the result does not depend on the threads.
  double sum = 0.0;
  for (double e : excess) sum += e;
  return weight_ * scale * sum;
}

void RegressionGuard::apply_to_batch(const StageObjective& stage, const Eigen::MatrixXd& points,
                                     std::span<double> costs, double best, double scale) const {
  if (!enabled()) return;
  // Branch and bound: in ascending order of the lower bounds, guard candidates until the next
  // bound exceeds the best guarded cost found. Usually the batch's leader holds no
  // regression and is the only one flown.
  std::vector<std::size_t> order(costs.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] < costs[b]; });
  for (std::size_t j : order) {
    if (!(costs[j] <= best)) break;
    const LadrcGainSet gains =
        stage.gains_at(std::span<const double>(points.col(static_cast<Eigen::Index>(j)).data(), stage.dim()));
    costs[j] += parallel_penalty(gains, scale);
    best = std::min(best, costs[j]);
  }
}

}  // namespace ladrc::objectives
