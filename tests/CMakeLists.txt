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
ladrc_target_defaults(ladrc_tests)
add_dependencies(ladrc_tests ladrc-tune)
gtest_discover_tests(ladrc_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The layout's one-way dependencies on the sources' includes (the links are checked when
# CMake configures, cmake/LadrcLayering.cmake).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Layout.SourcesIncludeOnlyTheFoldersBelowThem
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/layering_check.py ${PROJECT_SOURCE_DIR})
endif()
