#pragma once
// Keeps a tuning stage from buying a better stage cost with a worse flight elsewhere.
//
// A stage minimises the aggregate cost of its own scenarios, but its loops also fly every
// other stage's scenarios (the x stage retunes theta, which the altitude stage's flights
// use), and a mean over its own scenarios can trade one for another. The guard lists every
// (stage, scenario) flight of the job with its cost under the job's initial gains, and
// scores a candidate's regressions against those references:
//
//   penalty(g) = weight * scale * sum_f max(0, J_f(g) / J_f(initial) - 1)
//
// `scale` is the guarded stage's own cost at its start, so the penalty is in the stage's
// units: with weight 1000, a flight 0.1 % worse than with the initial gains costs as much as
// the whole stage cost, which makes the rule a constraint in practice while staying smooth
// enough for the swarm to be led back from a violation.
//
// The guard's flights are only flown for a candidate that could become the stage's best
// (apply_to_batch): the penalty is never negative, so the stage cost alone is a lower bound
// of the guarded cost, and a candidate whose lower bound already misses the best so far
// needs no exact value. The best cost a stage reports is therefore always a guarded one,
// while a particle's own record may be a lower bound (it only steers that particle).

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "objectives/stage_objective.hpp"

namespace ladrc::objectives {

struct GuardedFlight {
  const StageObjective* objective;  // owns the prepared scenario and the cost spec
  std::size_t scenario;             // index into objective->scenarios()
  double reference;                 // its cost with the job's initial gains
  std::string label;                // "stage/scenario", for reports
};

// max(0, cost / reference - 1), against a reference of at least 1e-9 and at most 1e9, so
// that it is finite for any finite cost.
double relative_regression(double cost, double reference);
// weight * scale * sum_i relative_regression(costs[i], references[i]), summed in order.
double regression_penalty(std::span<const double> costs, std::span<const double> references, double weight,
                          double scale);

class RegressionGuard {
 public:
  // weight >= 0 (0 switches the guard off); threads as for StageObjective.
  RegressionGuard(std::vector<GuardedFlight> flights, double weight, int threads);

  bool enabled() const { return weight_ > 0.0 && !flights_.empty(); }
  const std::vector<GuardedFlight>& flights() const { return flights_; }

  // Cost of every guarded flight with `gains`, in flights() order (serial).
  std::vector<double> flight_costs(const LadrcGainSet& gains) const;
  // weight * scale * the sum of relative regressions of flight_costs(gains).
  double penalty(const LadrcGainSet& gains, double scale) const;

  // costs[j]: the stage cost of column j of `points` (coordinates of `stage`), a lower bound
  // of its guarded cost. Adds the penalty to every cost that could still be the lowest
  // guarded cost, given `best` (the lowest so far), and leaves the others as lower bounds:
  // afterwards the smallest of costs and `best` is an exact guarded cost.
  void apply_to_batch(const StageObjective& stage, const Eigen::MatrixXd& points, std::span<double> costs, double best,
                      double scale) const;

 private:
  // penalty() with the flights flown in parallel.
  double parallel_penalty(const LadrcGainSet& gains, double scale) const;

  std::vector<GuardedFlight> flights_;
  double weight_;
  int threads_;
};

}  // namespace ladrc::objectives
