#pragma once
// The no-regression rule as the tuner applies it to a job: no stage may end any flight of
// itself or of an earlier stage worse than the job's initial gains fly it. Later stages'
// flights are theirs to guard. objectives/regression_guard.hpp has the penalty, why it is
// scaled as it is, and the branch and bound that flies the guard only where it can matter.
//
// JobGuard is built once per run: it flies every guarded flight with the job's initial
// gains for its reference. For each stage it hands out a StageGuard, which turns the
// stage's costs into guarded costs:
//
//   guarded(g) = J_stage(g) + P_own(g) + P_earlier(g)
//
// P_own over the stage's own flights, scored from the per-flight costs the stage objective
// computes anyway; P_earlier over the earlier stages' flights, flown only for candidates
// that could become the stage's best. Both are in units of the stage's cost at its start.
// A candidate that breaks a stage constraint is not guarded: its cost already exceeds any
// divergence.

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "config/job.hpp"
#include "objectives/regression_guard.hpp"
#include "objectives/stage_objective.hpp"

namespace ladrc::tuning {

class StageGuard {
 public:
  // `own_references`: the initial gains' cost of each of the stage's scenarios (empty: its
  // own flights are not guarded); `earlier`: the earlier stages' flights; `scale`: the
  // stage's cost at its start.
  StageGuard(const objectives::StageObjective& objective, std::vector<double> own_references,
             std::vector<objectives::GuardedFlight> earlier, double weight, int threads, double scale);

  // Whether apply_to_batch needs each flight's cost (the stage's own flights are guarded).
  bool needs_flight_costs() const { return !own_references_.empty(); }
  // The guarded cost of `gains`, whose stage cost is `stage_cost`.
  double cost(const objectives::LadrcGainSet& gains, double stage_cost) const;
  // costs[j]: the stage cost of column j of `points`; flight_costs: each (candidate,
  // scenario) flight's cost, candidate-major, when needs_flight_costs() (else empty); best:
  // the lowest guarded cost so far. Adds P_own to every cost, then P_earlier where it can
  // matter (RegressionGuard::apply_to_batch): afterwards the smallest of `costs` and `best`
  // is an exact guarded cost, the others may be lower bounds.
  void apply_to_batch(const Eigen::MatrixXd& points, std::span<double> costs, std::span<const double> flight_costs,
                      double best) const;

 private:
  double own_penalty(std::span<const double> scenario_costs) const;

  const objectives::StageObjective& objective_;
  std::vector<double> own_references_;
  objectives::RegressionGuard earlier_;
  double weight_;
  double scale_;
};

class JobGuard {
 public:
  // The flights of job.stages[i] for each i of `stages` (the stages the run tunes, in
  // order), flown with job.initial_gains for their references; none when the job's
  // no_regression_weight is 0. Threads as for StageObjective.
  JobGuard(const config::Job& job, const std::vector<std::size_t>& stages, int threads);

  // Flights no stage may regress on (0: the guard is off).
  std::size_t flight_count() const { return flights_.size(); }
  // The guard of the stage at `position` in `stages`, tuned with `objective`, whose cost at
  // its start is `scale`.
  StageGuard for_stage(std::size_t position, const objectives::StageObjective& objective, double scale) const;

 private:
  double weight_;
  int threads_;
  // The stages' objectives built from the initial gains: the flights point into them.
  std::vector<std::unique_ptr<objectives::StageObjective>> objectives_;
  std::vector<objectives::GuardedFlight> flights_;  // in stage order
  std::vector<std::size_t> flights_up_to_;          // flights of stages[0 .. p], for each position p
};

}  // namespace ladrc::tuning
