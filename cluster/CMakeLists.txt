# How `tune` runs as one of several processes: the launcher's environment, and either the
# single-process stand-in or, when MPI was found, the MPI cluster that spreads a stage's
# rollouts over the ranks through distributed/'s work farm (docs/distributed.md).
if(LADRC_HAVE_MPI)
  set(LADRC_CLUSTER_IMPLEMENTATION mpi_tune_cluster.cpp)
else()
  set(LADRC_CLUSTER_IMPLEMENTATION tune_cluster_local.cpp)
endif()
ladrc_library(cluster
  SOURCES
  launcher_env.cpp
  ${LADRC_CLUSTER_IMPLEMENTATION}
  LINKS ladrc::tuning ladrc::config)
if(LADRC_HAVE_MPI)
  target_link_libraries(ladrc_cluster PRIVATE ladrc::distributed)
endif()
