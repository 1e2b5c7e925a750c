# The MPI layer (docs/distributed.md): messages that never wait without a timeout, and a work
# farm that spreads indexed items over the ranks. Generic: it knows nothing of quadrotors,
# jobs or the tuner (app/mpi_tune_cluster.cpp wires it to them). Built only when MPI was
# found (LADRC_WITH_MPI), so that the rest of the project does not depend on it.
add_library(ladrc_distributed STATIC packet.cpp mpi_runtime.cpp link.cpp work_farm.cpp)
add_library(ladrc::distributed ALIAS ladrc_distributed)
target_include_directories(ladrc_distributed PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ladrc_distributed PUBLIC MPI::MPI_CXX)
ladrc_target_defaults(ladrc_distributed)
