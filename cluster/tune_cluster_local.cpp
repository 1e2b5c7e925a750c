// join_tune_cluster for a build without MPI (LADRC_WITH_MPI=OFF, or MPI not found): every
// run is a single process.

#include "cluster/launcher_env.hpp"
#include "cluster/tune_cluster.hpp"
#include "config/input_error.hpp"

namespace ladrc::cluster {

std::unique_ptr<TuneCluster> join_tune_cluster(double) {
  const std::optional<LaunchedRank> launched = launched_rank();
  if (launched && (launched->rank > 0 || launched->size > 1)) {
    throw config::InputError("started as rank " + std::to_string(launched->rank) +
                             (launched->size > 0 ? " of " + std::to_string(launched->size) : std::string()) +
                             " by an MPI launcher (" + launched->launcher +
                             " is set), but this ladrc-tune was built without MPI: every rank would run the whole job "
                             "alone. Rebuild with MPI (docs/distributed.md) or run a single process");
  }
  return nullptr;
}

}  // namespace ladrc::cluster
