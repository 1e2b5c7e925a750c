#pragma once
// How the tuner gets the costs of a stage's batch: the one interface between run_tune and
// whatever flies the rollouts. LocalStageEvaluator flies them in this process
// (StageObjective::evaluate, in parallel on the objective's threads); the MPI cluster's
// evaluator (cluster/mpi_tune_cluster.cpp, docs/distributed.md) spreads them over the ranks
// of an MPI run. TuneSettings::evaluator picks one; the tuner does not know which it has.
//
// Contract: evaluate() returns exactly what objective.evaluate() returns, bit for bit, so
// that a tuning result does not depend on how many processes or threads flew it
// (tests/mpi_tune_test.cpp checks the MPI one on 1, 2 and 3 ranks).

#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "objectives/stage_objective.hpp"

namespace ladrc::tuning {

class StageEvaluator {
 public:
  virtual ~StageEvaluator() = default;
  // job.stages[stage_index] is about to be tuned with `objective` (make_stage_objective of
  // that stage, from the gains objective.base()). Called for every stage that runs, also
  // for a stage a resumed run only replays.
  virtual void begin_stage(std::size_t stage_index, const objectives::StageObjective& objective) = 0;
  // As objective.evaluate(points, costs, per_flight): one cost per column of `points`, and
  // each (candidate, scenario) flight's cost into per_flight unless it is empty. The MPI
  // evaluator throws Interrupted once a stop is requested, and cluster::ClusterFailure if a
  // process is lost.
  virtual void evaluate(const objectives::StageObjective& objective, const Eigen::MatrixXd& points,
                        std::span<double> costs, std::span<double> per_flight) = 0;
};

// Every batch flown in this process.
class LocalStageEvaluator final : public StageEvaluator {
 public:
  void begin_stage(std::size_t, const objectives::StageObjective&) override {}
  void evaluate(const objectives::StageObjective& objective, const Eigen::MatrixXd& points, std::span<double> costs,
                std::span<double> per_flight) override {
    objective.evaluate(points, costs, per_flight);
  }
};

}  // namespace ladrc::tuning
