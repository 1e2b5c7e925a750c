cmake_minimum_required(VERSION 3.22)
project(ladrc-tune VERSION 0.1.0 DESCRIPTION "LADRC gain tuner for quadrotor cascades" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Tuning is simulation-bound: an unoptimised default build would misrepresent every timing.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LADRC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LADRC_BUILD_BENCH "Build the Google Benchmark benches" ON)
option(LADRC_NATIVE "Compile for this machine's CPU (-march=native); results stay deterministic per machine" OFF)
option(LADRC_WITH_PAGMO "Build the pagmo2 peer optimisers (compare, optimize) when pagmo2 is found" ON)
option(LADRC_WARNINGS_AS_ERRORS "Treat warnings in the project's own code as errors" OFF)
# The MPI evaluator (docs/distributed.md): AUTO builds it when an MPI is found, ON requires
# one, OFF leaves it out. Without it everything else builds and runs the same.
set(LADRC_WITH_MPI AUTO CACHE STRING "Build the MPI evaluator: AUTO, ON or OFF")
set_property(CACHE LADRC_WITH_MPI PROPERTY STRINGS AUTO ON OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(NLopt REQUIRED)
set(LADRC_HAVE_MPI OFF)
if(NOT LADRC_WITH_MPI STREQUAL "OFF")
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only; the C++ bindings are deprecated and unused
  if(LADRC_WITH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI COMPONENTS CXX)
  endif()
  set(LADRC_HAVE_MPI ${MPI_CXX_FOUND})
endif()
message(STATUS "ladrc: MPI evaluator ${LADRC_HAVE_MPI} (LADRC_WITH_MPI=${LADRC_WITH_MPI})")
# The MPI tests run `mpirun --allow-run-as-root --oversubscribe`: Open MPI's options. Left
# out of sanitizer builds, where Open MPI's own allocations (in components it dlcloses, so no
# suppression can name them) fail LeakSanitizer; the MPI code is still compiled there.
set(LADRC_MPI_TESTS OFF)
if(LADRC_HAVE_MPI AND MPIEXEC_EXECUTABLE AND NOT LADRC_SANITIZE)
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpiexec_version ERROR_QUIET)
  if(mpiexec_version MATCHES "Open MPI|OpenRTE|open-mpi")
    set(LADRC_MPI_TESTS ON)
  else()
    message(STATUS "ladrc: MPI tests left out: ${MPIEXEC_EXECUTABLE} is not Open MPI's mpirun")
  endif()
endif()
# pagmo2 is optional: a benchmark peer, never needed to tune (DESIGN.md).
if(LADRC_WITH_PAGMO)
  find_package(pagmo 2.18 CONFIG QUIET)
endif()
if(pagmo_FOUND)
  message(STATUS "pagmo2 ${pagmo_VERSION} found: building the pagmo: peer optimisers")
else()
  message(STATUS "pagmo2 not found (or LADRC_WITH_PAGMO=OFF): no pagmo: peer optimisers")
endif()

include(cmake/LadrcWarnings.cmake)

# One target per folder, dependencies pointing one way (README "Layout"): the runtime, the
# plant and the generic optimisers at the bottom; the simulator, the objectives; the input
# (config) and output layers; the tuner, its MPI cluster, the report and the optimiser
# comparison; the command line on top. Below them all, the one parallel loop every folder uses.
add_subdirectory(parallel)
add_subdirectory(control)
add_subdirectory(plant)
add_subdirectory(optimizer)
if(pagmo_FOUND)
  add_subdirectory(optimizer/pagmo)
endif()
if(LADRC_HAVE_MPI)
  add_subdirectory(distributed)
endif()
add_subdirectory(simulation)
add_subdirectory(objectives)
add_subdirectory(config)
add_subdirectory(output)
add_subdirectory(tuning)
add_subdirectory(cluster)
add_subdirectory(report)
add_subdirectory(compare)
add_subdirectory(app)
include(cmake/LadrcLayering.cmake)

if(LADRC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(LADRC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Install rules and the CMake package config of the controller runtime (ladrc::control).
include(cmake/LadrcInstall.cmake)

# Sanitizer (LADRC_SANITIZE=address,undefined) and libFuzzer (LADRC_FUZZ) builds of the
# project's own targets; last, so that it sees every target (docs/hardening.md).
include(cmake/LadrcSanitizers.cmake)
