# The MPI layer (docs/distributed.md): messages that never wait without a timeout, and a work
# farm that spreads indexed items over the ranks. Generic: it knows nothing of quadrotors,
# jobs or the tuner (cluster/mpi_tune_cluster.cpp wires it to them). Built only when MPI was
# found (LADRC_WITH_MPI), so that the rest of the project does not depend on it.
ladrc_library(distributed
  SOURCES
  packet.cpp
  mpi_runtime.cpp
  link.cpp
  work_farm.cpp
  LINKS MPI::MPI_CXX)
