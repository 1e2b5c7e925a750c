# One test binary for the whole suite: each concept's test is tests/<stem>_test.cpp and is
# picked up here without editing this file.
include(GoogleTest)
file(GLOB LADRC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# mpi_*_test.cpp need Open MPI's mpirun (LADRC_MPI_TESTS, top-level CMakeLists.txt).
if(NOT LADRC_MPI_TESTS)
  list(FILTER LADRC_TEST_SOURCES EXCLUDE REGEX "/mpi_[^/]*_test\\.cpp$")
endif()
add_executable(ladrc_tests ${LADRC_TEST_SOURCES})
target_link_libraries(ladrc_tests PRIVATE ladrc::cluster ladrc::tuning ladrc::report ladrc::compare ladrc::output
                                          ladrc::config ladrc::objectives ladrc::simulation ladrc::plant ladrc::control
                                          ladrc::optimizer GTest::gtest_main)
target_compile_definitions(ladrc_tests PRIVATE
  LADRC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LADRC_CLI_PATH="$<TARGET_FILE:ladrc-tune>")
if(LADRC_MPI_TESTS)
  target_compile_definitions(ladrc_tests PRIVATE LADRC_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
if(TARGET ladrc::optimizer_pagmo)
  # The pagmo peers' tests (optimizer_pagmo_adapter_test.cpp) and the module they load.
  target_link_libraries(ladrc_tests PRIVATE ladrc::optimizer_pagmo)
endif()
ladrc_target_defaults(ladrc_tests)
add_dependencies(ladrc_tests ladrc-tune)
# Labels (README "Building and testing by hand"): `unit` runs no process of ours (seconds:
# `ctest -L unit`), `cli` runs ladrc-tune as a user would, `mpi` runs it under mpirun, and
# `-slow` marks the suites whose tests take several seconds each. ctest -L takes a regular
# expression, so `-L cli` includes cli-slow, `-L slow` is every slow one and `-LE slow` the
# rest. One label per test: gtest_discover_tests flattens a list of labels. One discovery
# per label, filtering by suite name.
set(LADRC_CLI_SUITES "Cli*:BadInputCli*:OutputSafety*:TraceReplay*:TuneClusterCli*")
set(LADRC_SLOW_CLI_SUITES "BadInputCli*:CliTune*:CliResume*:CliReport*:CliSimulate*:CliOutputSet*")
gtest_discover_tests(ladrc_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*-${LADRC_CLI_SUITES}:Mpi*"
                     PROPERTIES TIMEOUT 300 LABELS unit)
gtest_discover_tests(ladrc_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${LADRC_CLI_SUITES}-${LADRC_SLOW_CLI_SUITES}"
                     PROPERTIES TIMEOUT 300 LABELS cli)
gtest_discover_tests(ladrc_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${LADRC_SLOW_CLI_SUITES}"
                     PROPERTIES TIMEOUT 300 LABELS cli-slow)
if(LADRC_MPI_TESTS)
  gtest_discover_tests(ladrc_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "Mpi*" PROPERTIES TIMEOUT 300 LABELS mpi-slow)
endif()
if(LADRC_MPI_TESTS AND LADRC_BUILD_BENCH)
  # The farm bench (bench/mpi_farm_bench.cpp) checks every item of every batch; 13 items over
  # 3 ranks with rank 0 taking over queued chunks exercises the guided chunks and the late
  # answers it drops.
  add_test(NAME MpiFarm.EveryItemComesBackRightOnThreeRanks
           COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 3
                   $<TARGET_FILE:ladrc_mpi_farm_bench> --items 13 --batches 300 --item-us 20)
  set_tests_properties(MpiFarm.EveryItemComesBackRightOnThreeRanks PROPERTIES TIMEOUT 120 LABELS mpi)
endif()

# An ignored configure() result is diagnosed ([[nodiscard]], docs/integration.md): the same
# file compiles as C++17 when the result is read and fails when it is dropped.
foreach(variant IN ITEMS Checked Ignored)
  set(extra "")
  if(variant STREQUAL "Checked")
    set(extra -DLADRC_CHECKED)
  endif()
  add_test(NAME Runtime.ConfigureResult${variant}Compiles
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Werror=unused-result ${extra}
                   -I${PROJECT_BINARY_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/compile/ignored_configure.cpp)
  set_tests_properties(Runtime.ConfigureResult${variant}Compiles PROPERTIES LABELS unit)
endforeach()
set_tests_properties(Runtime.ConfigureResultIgnoredCompiles PROPERTIES WILL_FAIL TRUE)

# The layout's one-way dependencies on the sources' includes (the links are checked when
# CMake configures, cmake/LadrcLayering.cmake).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Layout.SourcesIncludeOnlyTheFoldersBelowThem
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/layering_check.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(Layout.SourcesIncludeOnlyTheFoldersBelowThem PROPERTIES LABELS unit)
endif()
