#pragma once
// Optimisers side by side on one stage of a job: each optimiser runs from K seeds on the
// same objective with the same evaluation budget, and the runs are summarised as median /
// best / worst final cost, evaluations to reach a common target, wall time, and a median
// convergence curve (best cost against evaluations).

#include <cstdint>
#include <string>
#include <vector>

#include "config/json_reader.hpp"
#include "optimizer/summary.hpp"

namespace ladrc::compare {

struct ComparisonRun {
  std::string optimizer;
  std::uint64_t seed = 0;
  double best_cost = 0.0;
  std::size_t evaluations = 0;
  double wall_seconds = 0.0;
  std::string stop_reason;
  std::vector<double> best_x;                             // user coordinates (gains, for a job stage)
  std::size_t local_searches = 0, local_evaluations = 0;  // hpso's / sd's descents
  // (evaluations, best cost so far) at the end of each optimiser iteration.
  std::vector<std::pair<std::size_t, double>> convergence;
};

struct OptimizerStats {
  std::string optimizer;
  double median = 0.0, best = 0.0, worst = 0.0;
  double median_wall_seconds = 0.0;
  int reached = 0;  // runs whose best cost came to the target
  int runs = 0;
  // Median over the runs that reached it of the evaluations it took; -1 if none did.
  double median_evaluations_to_target = -1.0;
};

ComparisonRun make_run(const std::string& optimizer, std::uint64_t seed, const optimizer::Summary& summary);

// Evaluations a run needed to bring its best cost to <= target; -1 if it never did.
long evaluations_to_reach(const ComparisonRun& run, double target);
// Median of `values` (mean of the middle two for an even count); NaN if empty.
double median(std::vector<double> values);
std::vector<OptimizerStats> summarise(const std::vector<ComparisonRun>& runs,
                                      const std::vector<std::string>& optimizers, double target);
// Best cost so far of each optimiser's runs at `points` evaluations from 0 to budget, median
// over seeds; +inf where a run had not finished its first iteration.
std::vector<std::vector<double>> median_convergence(const std::vector<ComparisonRun>& runs,
                                                    const std::vector<std::string>& optimizers, std::size_t budget,
                                                    int points, std::vector<double>& grid);

}  // namespace ladrc::compare
