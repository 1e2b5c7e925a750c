// Validation built into the tuner (tuning/stage_validation.hpp, docs/jobs.md "Validation"):
// fresh noise seeds disjoint from every training seed, flown after each stage and at the
// end; the same on any thread count and after a resume; a job without noise validates on
// its variants only and says so; the flights change nothing the tuner decides.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "config/input_error.hpp"
#include "config/validation_loader.hpp"
#include "objectives/cost.hpp"
#include "simulation/closed_loop.hpp"
#include "test_support.hpp"
#include "tune_test_support.hpp"
#include "tuning/stage_validation.hpp"
#include "tuning/tune_outputs.hpp"

namespace ladrc::tuning {
namespace {

using namespace ladrc::testing;
using Json = nlohmann::json;

// The InputError message of parsing `job`, or "" when it parses.
std::string refusal(const Json& job) {
  try {
    parse_tiny_job(job);
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

// One stage tuning psi on `scenarios` (stage "scenarios" entries).
Json one_stage_job(const Json& scenarios) {
  Json job = tiny_job_json();
  Json stage = job["stages"][3];
  stage["scenarios"] = scenarios;
  job["stages"] = Json::array({stage});
  return job;
}

TEST(Validation, DefaultSeedsNeverOverlapTrainingSeeds) {
  // Training on the first default seeds themselves: the validation seeds step over them.
  Json job = tiny_job_json();
  job["stages"][0]["scenarios"][0] = {{"file", "scenarios/paper_hover_noise.json"},
                                      {"variants", {{"noise_seeds", {1, 1000001, 1000003}}}}};
  const config::Job parsed = parse_tiny_job(job);
  const std::set<std::uint64_t> training = config::training_noise_seeds(parsed.stages);
  EXPECT_EQ(training, (std::set<std::uint64_t>{1, 3, 1000001, 1000003}));  // 3: paper_disturbance
  const std::vector<std::uint64_t>& seeds = parsed.validation.noise_seeds;
  ASSERT_EQ(seeds.size(), static_cast<std::size_t>(config::kDefaultValidationSeeds));
  EXPECT_EQ(seeds.front(), 1000002u);
  EXPECT_EQ(std::set<std::uint64_t>(seeds.begin(), seeds.end()).size(), seeds.size()) << "a seed repeats";
  for (std::uint64_t s : seeds) EXPECT_FALSE(training.contains(s)) << s;
}

TEST(Validation, ExplicitSeedThatTrainsOrRepeatsIsRefusedAtItsPointer) {
  Json job = tiny_job_json();
  job["validation"] = {{"noise_seeds", {7, 1, 8, 7}}};  // 1: paper_hover_noise's seed
  const std::string message = refusal(job);
  EXPECT_NE(message.find("/validation/noise_seeds/1: seed 1 is a training seed"), std::string::npos) << message;
  EXPECT_NE(message.find("/validation/noise_seeds/3: seed 7 repeats /validation/noise_seeds/0"), std::string::npos)
      << message;
  job["validation"] = {{"noise_seeds", {7, 8}}};
  EXPECT_EQ(parse_tiny_job(job).validation.noise_seeds, (std::vector<std::uint64_t>{7, 8}));
}

TEST(Validation, BadNoiseSeedsAreRefusedNamingTheField) {
  for (const Json& bad : {Json(-1), Json(1001), Json("20"), Json(2.5), Json::array({"a"}), Json::array({-3})}) {
    Json job = tiny_job_json();
    job["validation"] = {{"noise_seeds", bad}};
    EXPECT_NE(refusal(job).find("/validation/noise_seeds"), std::string::npos) << bad.dump();
  }
  Json job = tiny_job_json();
  job["validation"] = {{"noise_seed", 3}};
  EXPECT_NE(refusal(job).find("/validation/noise_seed"), std::string::npos);
}

TEST(Validation, StatsAreMeanNearestRankP90WorstAndBest) {
  const std::vector<double> ten{10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  const ValidationStats s = validation_stats(ten);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  EXPECT_EQ(s.p90, 9.0);  // ceil(0.9 x 10) = 9th smallest
  EXPECT_EQ(s.worst, 10.0);
  EXPECT_EQ(s.best, 1.0);
  std::vector<double> twenty;
  for (int i = 1; i <= 20; ++i) twenty.push_back(i);
  EXPECT_EQ(validation_stats(twenty).p90, 18.0);
  const std::vector<double> one{4.0};
  EXPECT_EQ(validation_stats(one).p90, 4.0);
}

TEST(Validation, FlightsAreTheSeedsTimesTheEntrysOtherVariants) {
  Json job = one_stage_job(Json::array(
      {{{"file", "scenarios/paper_disturbance.json"},
        {"weight", 2.0},
        {"variants", {{"noise_seeds", {3, 4}}, {"mass_scale", {1.0, 1.3}}, {"inertia_scale", {0.8, 1.0, 1.2}}}}},
       "scenarios/paper_mass_plus30.json"}));
  job["validation"] = {{"noise_seeds", {11, 12, 13}}};
  const config::Job parsed = parse_tiny_job(job);
  const StageValidation v(parsed, parsed.stages[0], 2);
  ASSERT_EQ(v.entries().size(), 2u);
  const ValidationEntry& noisy = v.entries()[0];
  EXPECT_EQ(noisy.scenario, "paper_disturbance");
  EXPECT_TRUE(noisy.unseen);
  EXPECT_EQ(noisy.training.size(), 12u);
  EXPECT_EQ(noisy.count, 3u * 6u);    // 3 seeds x (2 masses x 3 inertias)
  EXPECT_EQ(noisy.weight, 2.0 * 12);  // as much of the stage cost as in training
  const ValidationEntry& quiet = v.entries()[1];
  EXPECT_FALSE(quiet.unseen);
  EXPECT_EQ(quiet.count, 1u);
  EXPECT_EQ(v.flight_count(), 19u);
}

// The validation part of metrics.json, which holds every validated number.
Json validation_of(const config::Job& job, const TuneOutcome& outcome) {
  return metrics_json(job, outcome)["validation"];
}

TEST(Validation, FlightFliesTheScenarioWithItsValidationSeedNotTheTrainingDraw) {
  Json job = one_stage_job(Json::array({"scenarios/paper_disturbance.json"}));
  job["validation"] = {{"noise_seeds", {7}}};
  const config::Job parsed = parse_tiny_job(job);
  const config::StageSpec& stage = parsed.stages.front();
  const StageValidation validation(parsed, stage, 1);
  ASSERT_EQ(validation.flight_count(), 1u);
  const std::vector<objectives::LadrcGainSet> gains{parsed.initial_gains};
  const double validated = validation.fly(gains).front();
  // The same flight built here from the training flight's scenario, as `simulate` flies a
  // scenario file whose noise seed is 7.
  const auto cost_with_seed = [&](std::uint64_t seed) {
    simulation::Scenario scenario = stage.scenarios.front().scenario;
    scenario.noise.seed = seed;
    const simulation::PreparedScenario p = simulation::prepare_scenario(scenario, stage.scenarios.front().plant);
    return objectives::rollout_cost(
        stage.cost, simulation::fly(p, objectives::make_ladrc_cascade(p.nominal, gains[0], parsed.eso)));
  };
  ASSERT_EQ(stage.scenarios.front().scenario.noise.seed, 3u);
  EXPECT_EQ(validated, cost_with_seed(7));
  EXPECT_NE(validated, cost_with_seed(3)) << "flew the training draw";
}

TEST(Validation, SameOnOneAndTwoThreads) {
  const config::Job job = tiny_job();
  Checkpoint one_log = fresh_checkpoint(job), two_log = fresh_checkpoint(job);
  const TuneOutcome one = tune(job, 1, one_log);
  const TuneOutcome two = tune(job, 2, two_log);
  ASSERT_EQ(one.validation.stages.size(), 4u);
  EXPECT_EQ(validation_of(job, one), validation_of(job, two));  // doubles compared with ==
  for (std::size_t s = 0; s < one.stages.size(); ++s) {
    EXPECT_EQ(one.stages[s].validated_after, two.stages[s].validated_after);
    EXPECT_EQ(one.stages[s].validated_job_initial, two.stages[s].validated_job_initial);
  }
}

TEST(Validation, BitIdenticalAfterInterruptAndResume) {
  const config::Job job = tiny_job();
  Checkpoint uninterrupted_log = fresh_checkpoint(job);
  const TuneOutcome uninterrupted = tune(job, 2, uninterrupted_log);
  TempDir dir;
  Checkpoint written = interrupted_checkpoint(job, uninterrupted_log.stage_batches[0].size() + 2, dir);  // stage 2
  const TuneOutcome resumed = tune(job, 1, written);
  EXPECT_EQ(validation_of(job, resumed), validation_of(job, uninterrupted));
  for (std::size_t s = 0; s < resumed.stages.size(); ++s)
    EXPECT_EQ(resumed.stages[s].validated_after, uninterrupted.stages[s].validated_after);
}

TEST(Validation, ChangesNothingTheTunerDecides) {
  Json off = tiny_job_json();
  off["validation"] = {{"noise_seeds", 0}};
  const config::Job with = tiny_job(), without = parse_tiny_job(off);
  Checkpoint with_log = fresh_checkpoint(with), without_log = fresh_checkpoint(without);
  const TuneOutcome a = tune(with, 2, with_log), b = tune(without, 2, without_log);
  EXPECT_EQ(gains_json(with, a), gains_json(without, b));
  for (std::size_t s = 0; s < with_log.stage_batches.size(); ++s) {
    ASSERT_EQ(with_log.stage_batches[s].size(), without_log.stage_batches[s].size());
    for (std::size_t k = 0; k < with_log.stage_batches[s].size(); ++k)
      EXPECT_EQ(with_log.stage_batches[s][k].costs, without_log.stage_batches[s][k].costs);
  }
  const Json v = validation_of(without, b);
  EXPECT_EQ(v["seeds"], Json::array());
  EXPECT_EQ(v["stages"], Json::array());
  EXPECT_EQ(v["off"], "validation.noise_seeds is 0 in the job");
}

TEST(Validation, JobWithoutNoiseValidatesOnItsVariantsOnlyAndSaysSo) {
  const Json job = one_stage_job(
      Json::array({{{"file", "scenarios/paper_mass_plus30.json"}, {"variants", {{"inertia_scale", {0.8, 1.2}}}}},
                   "scenarios/paper_inertia_minus30.json"}));
  const config::Job parsed = parse_tiny_job(job);
  EXPECT_TRUE(config::training_noise_seeds(parsed.stages).empty());
  Checkpoint log = fresh_checkpoint(parsed);
  const TuneOutcome outcome = tune(parsed, 2, log);
  const Json v = validation_of(parsed, outcome);
  ASSERT_EQ(v["stages"].size(), 1u);
  const Json& scenarios = v["stages"][0]["scenarios"];
  ASSERT_EQ(scenarios.size(), 2u);
  EXPECT_EQ(scenarios[0]["scenario"], "paper_mass_plus30");
  EXPECT_EQ(scenarios[0]["flights"], 2);  // its two variants, the training flights
  EXPECT_EQ(scenarios[1]["flights"], 1);
  for (const Json& s : scenarios) {
    EXPECT_EQ(s["unseen"], false);
    // Flown on the training flights, so the validated mean is the training cost exactly.
    EXPECT_EQ(s["final"]["mean"].get<double>(), s["train_cost"].get<double>()) << s["scenario"];
  }
  EXPECT_NE(v["note"].get<std::string>().find("no scenario of the job has noise"), std::string::npos) << v["note"];
  EXPECT_EQ(outcome.validation.seen_only().size(), 2u);
}

TEST(Validation, MetricsJsonHasTheDocumentedKeys) {
  const config::Job job = tiny_job();
  Checkpoint log = fresh_checkpoint(job);
  const TuneOutcome outcome = tune(job, 2, log);
  const Json m = metrics_json(job, outcome);
  for (const char* key : {"stages", "margins", "validation"}) EXPECT_TRUE(m.contains(key)) << key;
  const Json& v = m["validation"];
  for (const char* key : {"seeds", "stages", "worse_than_job_initial", "note"}) EXPECT_TRUE(v.contains(key)) << key;
  EXPECT_EQ(v["seeds"].size(), 20u);
  ASSERT_EQ(v["stages"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const Json& s = v["stages"][i];
    EXPECT_EQ(s["stage"], job.stages[i].name);
    for (const char* key : {"train_cost", "cost_final", "cost_job_initial", "cost_stage_tuned", "scenarios"})
      EXPECT_TRUE(s.contains(key)) << key;
    // The scenarios named as metrics.json's "stages" name them.
    ASSERT_EQ(s["scenarios"].size(), m["stages"][i]["scenarios"].size());
    for (std::size_t k = 0; k < s["scenarios"].size(); ++k) {
      const Json& sc = s["scenarios"][k];
      EXPECT_EQ(sc["scenario"], m["stages"][i]["scenarios"][k]["scenario"]);
      for (const char* key : {"weight", "unseen", "flights", "train_cost"}) EXPECT_TRUE(sc.contains(key)) << key;
      for (const char* set : {"final", "job_initial", "stage_tuned"}) {
        for (const char* stat : {"mean", "p90", "worst"}) EXPECT_TRUE(sc[set][stat].is_number()) << set << stat;
        EXPECT_LE(sc[set]["p90"].get<double>(), sc[set]["worst"].get<double>());
      }
      EXPECT_EQ(sc["flights"], sc["unseen"].get<bool>() ? 20 : 1);
      // The training cost is metrics.json's final cost of the flight.
      EXPECT_EQ(sc["train_cost"], m["stages"][i]["scenarios"][k]["final"]["cost"]);
    }
  }
}

}  // namespace
}  // namespace ladrc::tuning
