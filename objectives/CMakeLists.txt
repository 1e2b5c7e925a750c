# What a tuner minimises: the cost of a rollout, ensembles over scenario variants, the
# controllers built from a candidate's gains, the stage objective over a batch of candidates
# the no-regression guard, and the loop margins of a tuned gain set. Flying is simulation/'s.
ladrc_library(objectives
  SOURCES
  cost.cpp
  controller_setup.cpp
  ensemble.cpp
  lane_group_cost.cpp
  stage_objective.cpp
  regression_guard.cpp
  loop_margins.cpp
  LINKS ladrc::simulation ladrc::plant ladrc::control ladrc::parallel)
