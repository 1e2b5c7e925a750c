#include "compare/optimizer_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "optimizer/enums.hpp"

namespace ladrc::compare {

ComparisonRun make_run(const std::string& optimizer, std::uint64_t seed, const optimizer::Summary& summary) {
  ComparisonRun run;
  run.optimizer = optimizer;
  run.seed = seed;
  run.best_cost = summary.best_cost;
  run.evaluations = summary.evaluations;
  run.wall_seconds = summary.wall_seconds;
  run.stop_reason = optimizer::to_string(summary.stop_reason);
  run.best_x = summary.best_x;
  run.local_searches = summary.local_searches;
  run.local_evaluations = summary.local_evaluations;
  for (const optimizer::IterationRecord& r : summary.history) run.convergence.emplace_back(r.evaluations, r.best_cost);
  return run;
}

long evaluations_to_reach(const ComparisonRun& run, double target) {
  for (const auto& [evaluations, best] : run.convergence) {
    if (best <= target) return static_cast<long>(evaluations);
  }
  // The history closes iterations; a run can still end below the target mid-iteration.
  return run.best_cost <= target ? static_cast<long>(run.evaluations) : -1;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<OptimizerStats> summarise(const std::vector<ComparisonRun>& runs,
                                      const std::vector<std::string>& optimizers, double target) {
  std::vector<OptimizerStats> stats;
  for (const std::string& name : optimizers) {
    OptimizerStats s;
    s.optimizer = name;
    std::vector<double> costs, walls, to_target;
    for (const ComparisonRun& r : runs) {
      if (r.optimizer != name) continue;
      costs.push_back(r.best_cost);
      walls.push_back(r.wall_seconds);
      const long needed = evaluations_to_reach(r, target);
      if (needed >= 0) to_target.push_back(static_cast<double>(needed));
    }
    s.runs = static_cast<int>(costs.size());
    if (!costs.empty()) {
      s.median = median(costs);
      s.best = *std::min_element(costs.begin(), costs.end());
      s.worst = *std::max_element(costs.begin(), costs.end());
      s.median_wall_seconds = median(walls);
    }
    s.reached = static_cast<int>(to_target.size());
    s.median_evaluations_to_target = to_target.empty() ? -1.0 : median(to_target);
    stats.push_back(s);
  }
  return stats;
}

std::vector<std::vector<double>> median_convergence(const std::vector<ComparisonRun>& runs,
                                                    const std::vector<std::string>& optimizers, std::size_t budget,
                                                    int points, std::vector<double>& grid) {
  grid.clear();
  for (int i = 1; i <= points; ++i) grid.push_back(static_cast<double>(budget) * i / points);
  std::vector<std::vector<double>> curves;
  for (const std::string& name : optimizers) {
    std::vector<double> curve;
    for (double at : grid) {
      std::vector<double> values;
      for (const ComparisonRun& r : runs) {
        if (r.optimizer != name) continue;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [evaluations, cost] : r.convergence) {
          if (static_cast<double>(evaluations) <= at) best = cost;
        }
        // A run that ended before `at` keeps its final best.
        if (static_cast<double>(r.evaluations) <= at) best = std::min(best, r.best_cost);
        values.push_back(best);
      }
      curve.push_back(median(values));
    }
    curves.push_back(curve);
  }
  return curves;
}

}  // namespace ladrc::compare
