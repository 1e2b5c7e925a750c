# Files the tool writes and how it writes them: into a checked output directory that one run at a time locks, each
# file atomically or a whole set at once, never over what is not ours; numbers at full precision, traces, metrics as
# JSON, the progress line and its JSONL log, and the build's version.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/output/version.hpp @ONLY)
ladrc_library(output
  SOURCES
  atomic_file.cpp
  directory_lock.cpp
  file_descriptor.cpp
  file_set.cpp
  output_path.cpp
  unique_name.cpp
  output_directory.cpp
  gnuplot.cpp
  trace_csv.cpp
  metrics_json.cpp
  progress.cpp
  LINKS ladrc::config ladrc::simulation nlohmann_json::nlohmann_json)
target_include_directories(ladrc_output PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
