# The simulator: a scenario (references, noise, disturbances, faults) joined to the plant and
# a controller cascade into closed-loop rollouts, scalar and in lanes, with their metrics,
# traces and the fault sweeps. It scores nothing: objectives/ turns rollouts into costs.
ladrc_library(simulation
  SOURCES
  reference_signal.cpp
  scenario.cpp
  noise_table.cpp
  metrics_accumulator.cpp
  prepared_scenario.cpp
  trace_recorder.cpp
  batched_rollout.cpp
  fault_recovery.cpp
  fault_sweep.cpp
  LINKS ladrc::plant ladrc::control ladrc::parallel)
# The lanes' square roots (of clamped squares, >= 0) need no errno: without it they compile to
# the square-root instruction instead of a checked library call. -Wno-psabi: GCC notes that
# 64-byte vector values would pass differently with AVX-512; the lane functions are internal to
# the file, so no call crosses an ABI boundary.
set_source_files_properties(batched_rollout.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-Wno-psabi")
