#pragma once
// Small tuning jobs and a stop-requesting evaluator for the tests of the tuner as a library
// (tuner_test.cpp, stage_validation_test.cpp).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "config/job_loader.hpp"
#include "test_support.hpp"
#include "tuning/checkpoint.hpp"
#include "tuning/stage_evaluator.hpp"
#include "tuning/tuner.hpp"

namespace ladrc::testing {

// configs/quick.json (four stages, the guard, HPSO) on a budget of a second or two: the
// same stages, scenarios and code paths, a few dozen evaluations per stage. Built by
// editing the job's JSON, whose keys are the stable interface, and parsed as `tune` does.
inline nlohmann::json tiny_job_json(std::uint64_t seed = 1) {
  nlohmann::json job = nlohmann::json::parse(read_text(source_path("configs/quick.json")));
  job["seed"] = seed;
  job["optimizer"]["swarm_size"] = 6;
  job["optimizer"]["iterations"] = 3;
  job["optimizer"]["budget"] = 120;
  return job;
}

inline config::Job parse_tiny_job(const nlohmann::json& job) {
  return config::parse_job(job.dump(), "tiny quick.json", source_path("configs"));
}

inline config::Job tiny_job(std::uint64_t seed = 1) { return parse_tiny_job(tiny_job_json(seed)); }

// A fresh checkpoint for `job`, as `tune JOB` starts one.
inline tuning::Checkpoint fresh_checkpoint(const config::Job& job) {
  tuning::Checkpoint c;
  c.job_text = job.text;
  c.job_source = job.source;
  c.job_base_dir = source_path("configs");
  c.inputs = job.inputs;
  return c;
}

inline tuning::TuneOutcome tune(const config::Job& job, int threads, tuning::Checkpoint& checkpoint,
                                tuning::StageEvaluator* evaluator = nullptr) {
  tuning::TuneSettings settings;
  settings.threads = threads;
  settings.evaluator = evaluator;
  return tuning::run_tune(job, settings, checkpoint);
}

// Flies every batch locally, and after `stop_after` live batches requests a stop, as
// SIGINT would: the tuner must write its checkpoint and throw Interrupted at the next one.
class StoppingEvaluator final : public tuning::StageEvaluator {
 public:
  explicit StoppingEvaluator(std::size_t stop_after) : stop_after_(stop_after) {}
  void begin_stage(std::size_t stage_index, const objectives::StageObjective& objective) override {
    local_.begin_stage(stage_index, objective);
  }
  void evaluate(const objectives::StageObjective& objective, const Eigen::MatrixXd& points, std::span<double> costs,
                std::span<double> per_flight) override {
    local_.evaluate(objective, points, costs, per_flight);
    if (++batches_ == stop_after_) tuning::g_stop_requested = 1;
  }

 private:
  tuning::LocalStageEvaluator local_;
  std::size_t stop_after_;
  std::size_t batches_ = 0;
};

// Runs `job` on two threads until a stop is requested after `stop_after` live batches, as
// SIGINT would, expects Interrupted, and returns the checkpoint the run wrote in `dir`.
inline tuning::Checkpoint interrupted_checkpoint(const config::Job& job, std::size_t stop_after, const TempDir& dir) {
  tuning::TuneSettings settings;
  settings.threads = 2;
  settings.out_dir = dir.path().string();
  StoppingEvaluator stopping(stop_after);
  settings.evaluator = &stopping;
  tuning::Checkpoint cut = fresh_checkpoint(job);
  tuning::g_stop_requested = 0;
  EXPECT_THROW(tuning::run_tune(job, settings, cut), tuning::Interrupted);
  tuning::g_stop_requested = 0;
  return tuning::Checkpoint::load(settings.out_dir);
}

}  // namespace ladrc::testing
