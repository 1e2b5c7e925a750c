# A project outside ladrc-tune that flies tuned gains, the way flight firmware or a
# simulator would consume them: only the installed package, only the standard library.
#
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<prefix> \
#         -DLADRC_GAINS_DIR=<dir holding gains.hpp from `ladrc-tune tune`> \
#         [-DLADRC_GAINS_NAMESPACE=<the job's header_namespace, default tuned_gains>]
#   cmake --build build-consumer && build-consumer/hover
cmake_minimum_required(VERSION 3.16)
project(ladrc_consumer LANGUAGES CXX)

# The one dependency. Nothing else is searched for: if a runtime header reached for Eigen,
# NLopt, OpenMP or JSON this build would fail to compile (scripts/consumer_check.sh).
find_package(ladrc CONFIG REQUIRED)

set(LADRC_GAINS_DIR "" CACHE PATH "Folder holding the gains.hpp that `ladrc-tune tune` wrote")
if(NOT EXISTS "${LADRC_GAINS_DIR}/gains.hpp")
  message(FATAL_ERROR "LADRC_GAINS_DIR='${LADRC_GAINS_DIR}' holds no gains.hpp; run "
                      "`ladrc-tune tune <job> --out <dir>` and pass -DLADRC_GAINS_DIR=<dir>")
endif()
# The namespace gains.hpp declares: the job's `header_namespace` (docs/jobs.md), tuned_gains
# unless the job names another.
set(LADRC_GAINS_NAMESPACE "tuned_gains" CACHE STRING "Namespace of gains.hpp: the tuning job's header_namespace")
if(NOT LADRC_GAINS_NAMESPACE MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
  message(FATAL_ERROR "LADRC_GAINS_NAMESPACE='${LADRC_GAINS_NAMESPACE}' is not a C++ identifier; pass the "
                      "job's header_namespace")
endif()
set(LADRC_CONSUMER_SCALAR float CACHE STRING "Scalar of the controller: float (microcontroller) or double")
set_property(CACHE LADRC_CONSUMER_SCALAR PROPERTY STRINGS float double)

add_executable(hover main.cpp)
# The project's own source root first, as a firmware's build has it: a control/ folder of its
# own there must not shadow the runtime's headers (<ladrc/control/...>).
target_include_directories(hover PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${LADRC_GAINS_DIR})
target_link_libraries(hover PRIVATE ladrc::control)
target_compile_definitions(hover PRIVATE LADRC_CONSUMER_SCALAR=${LADRC_CONSUMER_SCALAR}
                                         LADRC_GAINS_NAMESPACE=${LADRC_GAINS_NAMESPACE})
# C++17, no exceptions, no RTTI: the settings of a typical embedded build, which the runtime
# must compile under.
set_target_properties(hover PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
# The runtime headers get the same warnings as this file (imported include folders are
# otherwise -isystem, which would hide them).
set_target_properties(hover PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hover PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic
                                       -Wconversion -Wdouble-promotion)
  # scripts/consumer_check.sh turns warnings into errors; a first build elsewhere should not
  # fail on a new compiler's new warning.
  option(LADRC_CONSUMER_STRICT "Treat warnings (in this file and the runtime headers) as errors" OFF)
  if(LADRC_CONSUMER_STRICT)
    target_compile_options(hover PRIVATE -Werror)
  endif()
endif()
