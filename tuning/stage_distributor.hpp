#pragma once
// The tuner's hook for flying a stage's batches on more than one process (docs/distributed.md).
// run_tune calls begin_stage when it builds a stage's objective and evaluate for every live
// batch; an implementation must return exactly what objective.evaluate returns, bit for bit,
// so that the result does not depend on how many processes flew it. The MPI implementation
// is cluster/mpi_tune_cluster.cpp; without MPI there is none and the tuner evaluates in-process.

#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "objectives/stage_objective.hpp"

namespace ladrc::tuning {

class StageDistributor {
 public:
  virtual ~StageDistributor() = default;
  // job.stages[stage_index] is about to be tuned with `objective`, which
  // make_stage_objective built from the gains `base`.
  virtual void begin_stage(std::size_t stage_index, const objectives::LadrcGainSet& base,
                           const objectives::StageObjective& objective) = 0;
  // As objective.evaluate(points, costs, per_flight). Throws Interrupted once a stop is
  // requested, and ClusterFailure if a process is lost.
  virtual void evaluate(const objectives::StageObjective& objective, const Eigen::MatrixXd& points,
                        std::span<double> costs, std::span<double> per_flight) = 0;
};

}  // namespace ladrc::tuning
