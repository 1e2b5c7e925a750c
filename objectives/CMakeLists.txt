# What a tuner minimises: the cost of a rollout, ensembles over scenario variants, the
# controllers built from a candidate's gains, the stage objective over a batch of candidates
# and the no-regression guard. Flying is simulation/'s.
ladrc_library(objectives
  SOURCES
  cost.cpp
  controller_setup.cpp
  ensemble.cpp
  lane_group_cost.cpp
  stage_objective.cpp
  regression_guard.cpp
  LINKS ladrc::simulation ladrc::plant ladrc::control ladrc::parallel)
