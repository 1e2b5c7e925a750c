#pragma once
// The processes an MPI launcher (mpirun, srun) started for one `tune` run: rank 0 runs the
// tuner, writes every output and checkpoint; the other ranks load the same job from rank 0
// and fly the rollouts it hands them (docs/distributed.md). Only `tune` uses it.
//
// Built from cluster/mpi_tune_cluster.cpp with MPI, from cluster/tune_cluster_local.cpp without:
// then there is never a cluster, and a launch as several ranks is refused.

#include <memory>
#include <stdexcept>
#include <string>

#include "config/job.hpp"
#include "tuning/checkpoint.hpp"

namespace ladrc::tuning {
class StageEvaluator;
}

namespace ladrc::cluster {

// A rank was lost (died, hung or unreachable) during a run: the job cannot finish, but its
// checkpoint can be resumed on the ranks that are left, or on none.
class ClusterFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TuneCluster {
 public:
  virtual ~TuneCluster() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;

  // Ranks other than 0: serve rank 0 until it is done; returns the process's exit code.
  // `threads_option` is this rank's --threads (0: the job's setting).
  virtual int serve(int threads_option) = 0;
  // Rank 0: hands every rank the job as the checkpoint holds it and waits until each has
  // loaded it. Throws InputError naming the rank when one cannot (a scenario file missing on
  // its host, another build of the tool).
  // `job` is the checkpoint's job as rank 0 parsed it (it must outlive the run);
  // threads_option is rank 0's --threads.
  virtual void share_job(const tuning::Checkpoint& checkpoint, const config::Job& job, int threads_option) = 0;
  // Rank 0: the evaluator that spreads the tuner's batches over every rank
  // (TuneSettings::evaluator); null when this is the only rank.
  virtual tuning::StageEvaluator* evaluator() = 0;
  // Rank 0, after share_job: the ranks, threads and hosts in a few words, for the outputs.
  virtual std::string layout() const = 0;
  // Rank 0, after the run: where the time went (batches, rollouts, rank 0's share and cost
  // per rollout, the rest of the run's `wall_seconds` that rank 0 spent alone).
  virtual std::string statistics(double wall_seconds) const = 0;
  // Ends every rank now (MPI_Abort): after a lost rank or an interruption, when a clean
  // shutdown could wait forever for a process that is gone.
  [[noreturn]] virtual void abort(int exit_code) = 0;
};

// The cluster this process belongs to, or null when it runs alone (not started by an MPI
// launcher, or as its only rank). rank_timeout_seconds: how long rank 0 waits for a rank
// before declaring it lost. Throws InputError when started as one of several ranks by a
// build without MPI.
std::unique_ptr<TuneCluster> join_tune_cluster(double rank_timeout_seconds);

}  // namespace ladrc::cluster
