// The tuner as a library (tuning/tuner.hpp), without the command line: a job built in C++
// in, gains and metrics out. The same job and seed give the same gains on any thread count
// and after an interruption and resume; the outcome holds what `tune` writes; bad stage
// names and foreign checkpoints are refused.

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "objectives/loop_margins.hpp"
#include "test_support.hpp"
#include "tune_test_support.hpp"
#include "tuning/checkpoint.hpp"
#include "tuning/stage_evaluator.hpp"
#include "tuning/stage_setup.hpp"
#include "tuning/tune_outputs.hpp"
#include "tuning/tuner.hpp"

namespace ladrc::tuning {
namespace {

using namespace ladrc::testing;
using Json = nlohmann::json;

// Bit for bit: == on doubles.
void expect_same_gains(const objectives::LadrcGainSet& a, const objectives::LadrcGainSet& b) {
  for (control::Loop l : control::kAllLoops) {
    const int i = control::loop_index(l);
    EXPECT_EQ(a[i].b0, b[i].b0) << control::loop_name(l);
    EXPECT_EQ(a[i].w0, b[i].w0) << control::loop_name(l);
    EXPECT_EQ(a[i].wc, b[i].wc) << control::loop_name(l);
  }
}

TEST(Tuner, SameJobAndSeedGiveBitIdenticalGainsOnOneAndTwoThreads) {
  const config::Job job = tiny_job();
  Checkpoint one_log = fresh_checkpoint(job), two_log = fresh_checkpoint(job);
  const TuneOutcome one = tune(job, 1, one_log);
  const TuneOutcome two = tune(job, 2, two_log);
  expect_same_gains(one.gains, two.gains);
  ASSERT_EQ(one.stages.size(), two.stages.size());
  for (std::size_t s = 0; s < one.stages.size(); ++s) {
    EXPECT_EQ(one.stages[s].cost_after, two.stages[s].cost_after) << one.stages[s].name;
    EXPECT_EQ(one.stages[s].summary.evaluations, two.stages[s].summary.evaluations) << one.stages[s].name;
  }
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(two.threads, 2);
}

TEST(Tuner, ResumeFromACheckpointWrittenHalfWayGivesTheUninterruptedGains) {
  const config::Job job = tiny_job();
  Checkpoint uninterrupted_log = fresh_checkpoint(job);
  const TuneOutcome uninterrupted = tune(job, 2, uninterrupted_log);
  ASSERT_TRUE(uninterrupted_log.complete);
  ASSERT_EQ(uninterrupted_log.stage_batches.size(), 4u);
  // Half-way: in the middle of the second stage.
  const std::size_t stop_after =
      uninterrupted_log.stage_batches[0].size() + uninterrupted_log.stage_batches[1].size() / 2;

  TempDir dir;
  Checkpoint written = interrupted_checkpoint(job, stop_after, dir);
  EXPECT_FALSE(written.complete);
  ASSERT_EQ(written.stage_batches.size(), 4u);
  EXPECT_EQ(written.stage_batches[0].size(), uninterrupted_log.stage_batches[0].size());
  EXPECT_EQ(written.stage_batches[1].size(), uninterrupted_log.stage_batches[1].size() / 2);
  EXPECT_TRUE(written.stage_batches[2].empty());

  // Resumed on one thread: neither the cut nor the thread count shows in the result.
  const TuneOutcome resumed = tune(job, 1, written);
  expect_same_gains(resumed.gains, uninterrupted.gains);
  EXPECT_TRUE(written.complete);
  for (std::size_t s = 0; s < 4; ++s) {
    ASSERT_EQ(written.stage_batches[s].size(), uninterrupted_log.stage_batches[s].size()) << "stage " << s;
    for (std::size_t b = 0; b < written.stage_batches[s].size(); ++b) {
      EXPECT_EQ(written.stage_batches[s][b].points_hash, uninterrupted_log.stage_batches[s][b].points_hash);
      EXPECT_EQ(written.stage_batches[s][b].costs, uninterrupted_log.stage_batches[s][b].costs);
    }
  }
  EXPECT_EQ(resumed.evaluations, uninterrupted.evaluations);
}

TEST(Tuner, OutcomeHoldsEveryStagesCostsAndMetricsThatTuneWrites) {
  const config::Job job = tiny_job();
  Checkpoint log = fresh_checkpoint(job);
  const TuneOutcome outcome = tune(job, 2, log);

  ASSERT_EQ(outcome.stages.size(), job.stages.size());
  std::size_t evaluations = 0;
  objectives::LadrcGainSet entering = job.initial_gains;
  for (std::size_t s = 0; s < outcome.stages.size(); ++s) {
    const StageOutcome& stage = outcome.stages[s];
    const config::StageSpec& spec = job.stages[s];
    SCOPED_TRACE(spec.name);
    EXPECT_EQ(stage.name, spec.name);
    EXPECT_EQ(stage.loops, spec.loops);
    // Each stage starts where the previous one left, and leaves its start unless it improved.
    expect_same_gains(stage.before, entering);
    if (!stage.improved) {
      expect_same_gains(stage.after, stage.before);
      EXPECT_EQ(stage.cost_after, stage.cost_before);
    }
    entering = stage.after;
    // One entry per scenario in every table of metrics.json.
    const std::size_t scenarios = spec.scenarios.size();
    EXPECT_EQ(stage.scenario_names.size(), scenarios);
    EXPECT_EQ(stage.scenario_weights.size(), scenarios);
    for (const auto* metrics :
         {&stage.metrics_before, &stage.metrics_after, &stage.metrics_job_initial, &stage.metrics_final})
      EXPECT_EQ(metrics->size(), scenarios);
    for (const auto* costs : {&stage.scenario_costs_before, &stage.scenario_costs_after,
                              &stage.scenario_costs_job_initial, &stage.scenario_costs_final})
      EXPECT_EQ(costs->size(), scenarios);
    EXPECT_GT(stage.summary.evaluations, 0u);
    EXPECT_EQ(stage.seed, stage_seed(job.seed, s));
    evaluations += stage.summary.evaluations;
    for (control::Loop l : spec.loops) EXPECT_EQ(outcome.tuned_by[control::loop_index(l)], spec.name);
  }
  expect_same_gains(outcome.gains, entering);
  EXPECT_EQ(outcome.evaluations, evaluations);
  // The job's start and end, flown by the same objectives: the first stage started from the
  // initial gains, and the last stage's gains are the final ones.
  EXPECT_EQ(outcome.stages.front().cost_job_initial, outcome.stages.front().cost_before);
  EXPECT_EQ(outcome.stages.back().cost_final, outcome.stages.back().cost_after);
  EXPECT_GT(outcome.guarded_flights, 0u);

  // gains.json as `tune` writes it from this outcome.
  const config::Json gains = gains_json(job, outcome);
  EXPECT_EQ(gains["cost"]["stages"].size(), job.stages.size());
  for (const config::StageSpec& spec : job.stages) {
    for (control::Loop l : spec.loops) {
      const config::Json& entry = gains["controllers"][control::loop_name(l)];
      EXPECT_EQ(entry["cascade"], spec.name);
      EXPECT_EQ(entry["wc"].get<double>(), outcome.gains[control::loop_index(l)].wc);
    }
  }
}

TEST(Tuner, OutputsGiveTheMarginsOfEveryLoopOfTheFinalGains) {
  const config::Job job = tiny_job();
  Checkpoint log = fresh_checkpoint(job);
  const TuneOutcome outcome = tune(job, 2, log);
  const auto expected = objectives::cascade_margins(job.plant, outcome.gains, job.eso);
  const config::Json margins = metrics_json(job, outcome)["margins"];
  ASSERT_EQ(margins.size(), static_cast<std::size_t>(control::kLoopCount));
  for (control::Loop l : control::kAllLoops) {
    SCOPED_TRACE(control::loop_name(l));
    const objectives::LoopMargins& m = expected[control::loop_index(l)];
    const config::Json& entry = margins[control::loop_name(l)];
    // quick.json's gains fly: every loop closes stably on its nominal plant.
    EXPECT_TRUE(entry["stable"].get<bool>());
    ASSERT_TRUE(m.phase_margin_deg);
    EXPECT_EQ(entry["phase_margin_deg"].get<double>(), *m.phase_margin_deg);
    EXPECT_EQ(entry["gain_margin_lower_db"].is_null(), !m.gain_margin_lower_db);
    EXPECT_EQ(entry["bandwidth_rad_s"].is_null(), !m.bandwidth_rad_s);
  }
  // table.md: three margin columns on every row of a tuned loop.
  const std::string table = table_markdown(job, outcome);
  EXPECT_NE(table.find("| phase margin [deg] | gain margin [dB] | bandwidth [rad/s] |"), std::string::npos);
  char phase[32];
  const int theta = control::loop_index(control::Loop::kTheta);
  std::snprintf(phase, sizeof phase, "| %.1f | ", *expected[theta].phase_margin_deg);
  EXPECT_NE(table.find(phase), std::string::npos) << table;
}

TEST(Tuner, OnlyStageTunesThatStageAloneFromTheInitialGains) {
  const config::Job job = tiny_job();
  Checkpoint log = fresh_checkpoint(job);
  TuneSettings settings;
  settings.threads = 2;
  settings.only_stage = "yaw";
  const TuneOutcome outcome = run_tune(job, settings, log);
  ASSERT_EQ(outcome.stages.size(), 1u);
  EXPECT_EQ(outcome.stages[0].name, "yaw");
  expect_same_gains(outcome.stages[0].before, job.initial_gains);
  for (control::Loop l : control::kAllLoops)
    EXPECT_EQ(outcome.tuned_by[control::loop_index(l)], l == control::Loop::kPsi ? "yaw" : "") << control::loop_name(l);
  // Only that stage's log is filled.
  EXPECT_TRUE(log.stage_batches[0].empty());
  EXPECT_FALSE(log.stage_batches[3].empty());
}

TEST(Tuner, UnknownOnlyStageIsRefusedNamingTheJobsStages) {
  const config::Job job = tiny_job();
  Checkpoint log = fresh_checkpoint(job);
  TuneSettings settings;
  settings.only_stage = "roll";
  try {
    run_tune(job, settings, log);
    FAIL() << "expected InputError";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stages are altitude x y yaw"), std::string::npos) << e.what();
  }
}

TEST(Tuner, CheckpointOfAnotherSeedIsRefusedAsAReplayMismatch) {
  const config::Job seed_one = tiny_job(1);
  Checkpoint log = fresh_checkpoint(seed_one);
  TuneSettings settings;
  settings.threads = 2;
  settings.only_stage = "yaw";  // the cheapest way to a log
  run_tune(seed_one, settings, log);
  try {
    run_tune(tiny_job(2), settings, log);
    FAIL() << "expected ReplayMismatch";
  } catch (const ReplayMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("stage yaw, batch 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ladrc::tuning
