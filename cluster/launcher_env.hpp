#pragma once
// Whether an MPI launcher started this process, and as which rank of how many, from the
// variables launchers set: Open MPI's mpirun (OMPI_COMM_WORLD_RANK/_SIZE), PMI-1/2 as set by
// MPICH's hydra and `srun --mpi=pmi2` (PMI_RANK/PMI_SIZE), PMIx as set by `srun --mpi=pmix`
// and PRRTE (PMIX_RANK), and SLURM's srun itself (SLURM_PROCID/SLURM_STEP_NUM_TASKS).
//
// Read without MPI, so that a build without MPI can refuse to run as one of several ranks:
// each would run the whole job and write the same outputs, none knowing of the others.

#include <functional>
#include <optional>
#include <string>

namespace ladrc::cluster {

struct LaunchedRank {
  int rank = 0;
  int size = 0;          // 0 when the launcher did not say
  std::string launcher;  // the variable that told, for messages
};

using EnvLookup = std::function<const char*(const char*)>;

// nullopt when no launcher variable is set (or none parses as a count).
std::optional<LaunchedRank> launched_rank(const EnvLookup& getenv);
std::optional<LaunchedRank> launched_rank();  // from this process's environment

}  // namespace ladrc::cluster
