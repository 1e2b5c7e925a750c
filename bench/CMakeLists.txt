file(GLOB LADRC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
# mpi_*_bench.cpp run under mpirun, one program each (docs/distributed.md).
list(FILTER LADRC_BENCH_SOURCES EXCLUDE REGEX "/mpi_[^/]*_bench\\.cpp$")
if(LADRC_BENCH_SOURCES)
  add_executable(ladrc_bench ${LADRC_BENCH_SOURCES})
  target_link_libraries(ladrc_bench PRIVATE ladrc::config ladrc::objectives ladrc::simulation ladrc::plant
                                            ladrc::control ladrc::optimizer benchmark::benchmark_main)
  target_compile_definitions(ladrc_bench PRIVATE LADRC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  ladrc_target_defaults(ladrc_bench)
endif()
if(LADRC_HAVE_MPI)
  add_executable(ladrc_mpi_farm_bench mpi_farm_bench.cpp)
  target_link_libraries(ladrc_mpi_farm_bench PRIVATE ladrc::distributed)
  ladrc_target_defaults(ladrc_mpi_farm_bench)
  if(LADRC_BUILD_TESTS AND LADRC_MPI_TESTS)
    # The bench checks every item of every batch; 13 items over 3 ranks with rank 0 taking
    # over queued chunks exercises the guided chunks and the late answers it drops.
    add_test(NAME MpiFarm.EveryItemComesBackRightOnThreeRanks
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 3
                     $<TARGET_FILE:ladrc_mpi_farm_bench> --items 13 --batches 300 --item-us 20)
    set_tests_properties(MpiFarm.EveryItemComesBackRightOnThreeRanks PROPERTIES TIMEOUT 120)
  endif()
endif()
