# Generic box-bounded minimisers over a batch objective; knows nothing of quadrotors (no
# dependency on any folder of the project, and no JSON: cmake/LadrcLayering.cmake checks it).
# NLopt through its C API (<nlopt.h>): the callback boundary is explicit, which is where
# exceptions must be stopped.
ladrc_library(optimizer
  SOURCES
  batch_evaluator.cpp
  bounds_scaling.cpp
  counted_objective.cpp
  enums.cpp
  hpso.cpp
  nlopt_adapter.cpp
  optimizer_registry.cpp
  pso.cpp
  random_stream.cpp
  run_recorder.cpp
  steepest_descent.cpp
  summary.cpp
  test_functions.cpp
  LINKS Eigen3::Eigen ladrc::parallel NLopt::nlopt)
