// A job's gains are tuned at its airframe's sample time (config/flown_sample_time.hpp): a job
// whose plant sets 0.05 s flies every scenario at 0.05 s and gains.json and gains.hpp say
// so; a scenario that sets another plant.sample_time is refused at its entry.

#include "config/flown_sample_time.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "tune_test_support.hpp"
#include "tuning/tune_outputs.hpp"

namespace ladrc {
namespace {

using namespace ladrc::testing;
using nlohmann::json;

// quick.json's yaw stage alone on a copy of paper_attitude_steps.json with `scenario_plant`,
// the job's plant `job_plant`, beside a second stage on the shipped scenario.
config::Job job_with(const TempDir& dir, const json& job_plant, const json& scenario_plant) {
  json scenario = json::parse(read_text(source_path("configs/scenarios/paper_attitude_steps.json")));
  if (!scenario_plant.is_null()) scenario["plant"] = scenario_plant;
  dir.write("steps.json", scenario.dump(2));
  json job = tiny_job_json();
  json yaw = job["stages"][3];
  yaw["scenarios"] = json::array({dir.file("steps.json")});
  json altitude = job["stages"][0];
  altitude["scenarios"] = json::array({source_path("configs/scenarios/paper_attitude_steps.json")});
  job["stages"] = json::array({yaw, altitude});
  if (!job_plant.is_null()) job["plant"] = job_plant;
  return config::parse_job(job.dump(), dir.file("job.json"), dir.path().string());
}

TEST(FlownSampleTime, EveryFlightGainsJsonAndHeaderFlyTheAirframesSampleTime) {
  TempDir dir;
  const config::Job job = job_with(dir, {{"sample_time", 0.05}}, nullptr);
  EXPECT_EQ(job.plant.sample_time, 0.05);
  for (const config::StageSpec& s : job.stages) {
    for (const config::StageScenarioSpec& f : s.scenarios) EXPECT_EQ(f.plant.sample_time, 0.05) << f.name;
  }
  tuning::TuneOutcome outcome;
  outcome.gains = job.initial_gains;
  const json gains = tuning::gains_json(job, outcome);
  EXPECT_EQ(gains["job"]["sample_time"].get<double>(), 0.05);
  EXPECT_EQ(gains["airframe"]["sample_time"].get<double>(), 0.05);
  const std::string header = tuning::gains_header(job, outcome);
  EXPECT_NE(header.find("kSampleTime = 0.05;"), std::string::npos) << header;
}

TEST(FlownSampleTime, ScenarioAtTheAirframesSampleTimeIsAccepted) {
  TempDir dir;
  EXPECT_EQ(job_with(dir, {{"sample_time", 0.05}}, {{"sample_time", 0.05}}).plant.sample_time, 0.05);
}

TEST(FlownSampleTime, ScenarioAtAnotherSampleTimeIsRefusedAtItsEntryNamingBoth) {
  TempDir dir;
  try {
    job_with(dir, nullptr, {{"sample_time", 0.05}});
    FAIL() << "a scenario flying 0.05 s in a job at 0.01 s was accepted";
  } catch (const config::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("/stages/0/scenarios/0: scenario paper_attitude_steps sets plant.sample_time 0.05 s, "
                           "but the job's airframe flies 0.01 s"),
              std::string::npos)
        << message;
    EXPECT_EQ(message.find("/stages/1/"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace ladrc
