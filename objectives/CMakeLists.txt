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
  regression_guard.cpp)
add_library(ladrc::objectives ALIAS ladrc_objectives)
target_include_directories(ladrc_objectives PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ladrc_objectives PUBLIC ladrc::plant ladrc::control OpenMP::OpenMP_CXX)
ladrc_target_defaults(ladrc_objectives)
