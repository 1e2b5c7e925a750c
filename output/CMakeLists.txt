# Files the tool writes and how it writes them: into a checked output directory, atomically, numbers at full precision,
# traces, metrics as JSON, the progress line and its JSONL log, and the build's version.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/output/version.hpp @ONLY)
ladrc_library(output
  SOURCES
  atomic_file.cpp
  output_directory.cpp
  gnuplot.cpp
  trace_csv.cpp
  metrics_json.cpp
  progress.cpp
  LINKS ladrc::config ladrc::simulation nlohmann_json::nlohmann_json)
target_include_directories(ladrc_output PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
