# The tuner as a library: a config::Job in, tuned gains and metrics out, stage by stage, with
# checkpoints that resume bit for bit and the files a run leaves (table, gains.json,
# gains.hpp, metrics, history).
ladrc_library(tuning
  SOURCES
  evaluation_log.cpp
  checkpoint.cpp
  stage_setup.cpp
  stage_cost.cpp
  stage_guard.cpp
  stage_batches.cpp
  stage_validation.cpp
  tuner.cpp
  tune_outputs.cpp
  box_walls.cpp
  LINKS ladrc::config ladrc::output ladrc::objectives ladrc::optimizer ladrc::parallel Eigen3::Eigen)
