# Files the tool writes and how it writes them: into a checked output directory that one run at a time locks, each
# file atomically or a whole set at once, never over what is not ours; numbers at full precision, traces, metrics as
# JSON, the progress line and its JSONL log, and the build's version.
# The commit the build came from, so that a checkpoint can tell a resume by another build (whose flights may differ)
# from its own; taken when CMake configures, "unknown" outside a git checkout.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE LADRC_BUILD_ID OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR LADRC_BUILD_ID STREQUAL "")
  set(LADRC_BUILD_ID "unknown")
endif()
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/output/version.hpp @ONLY)
ladrc_library(output
  SOURCES
  atomic_file.cpp
  directory_lock.cpp
  file_descriptor.cpp
  file_set.cpp
  staged_directory.cpp
  output_path.cpp
  unique_name.cpp
  output_directory.cpp
  gnuplot.cpp
  trace_csv.cpp
  metrics_json.cpp
  progress.cpp
  LINKS ladrc::config ladrc::simulation nlohmann_json::nlohmann_json)
target_include_directories(ladrc_output PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
