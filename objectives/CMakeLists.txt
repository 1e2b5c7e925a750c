add_library(ladrc_objectives
  reference_signal.cpp
  scenario.cpp
  noise_table.cpp
  metrics_accumulator.cpp
  cost.cpp
  prepared_scenario.cpp
  controller_setup.cpp
  trace_recorder.cpp
  ensemble.cpp
  stage_objective.cpp
  regression_guard.cpp
  batched_rollout.cpp)
add_library(ladrc::objectives ALIAS ladrc_objectives)
target_include_directories(ladrc_objectives PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ladrc_objectives PUBLIC ladrc::plant ladrc::control OpenMP::OpenMP_CXX)
ladrc_target_defaults(ladrc_objectives)
# The lanes' square roots (of clamped squares, >= 0) need no errno: without it they compile to
# the square-root instruction instead of a checked library call. -Wno-psabi: GCC notes that
# 64-byte vector values would pass differently with AVX-512; the lane functions are internal to
# the file, so no call crosses an ABI boundary.
set_source_files_properties(batched_rollout.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-Wno-psabi")
