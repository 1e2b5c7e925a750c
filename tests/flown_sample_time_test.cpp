// A job records the sample time its flights fly (config/flown_sample_time.hpp): a scenario
// that sets plant.sample_time 0.05 tunes at 0.05 s, and gains.json and gains.hpp say so; a
// job whose flights mix sample times is refused at the entry that differs.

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

// quick.json's yaw stage alone, its scenario a copy of paper_attitude_steps.json flown at
// `sample_time`, beside a second stage on the shipped scenario (0.01 s).
config::Job job_with_sample_time(const TempDir& dir, double sample_time, bool second_stage_at_default) {
  json scenario = json::parse(read_text(source_path("configs/scenarios/paper_attitude_steps.json")));
  scenario["plant"] = {{"sample_time", sample_time}};
  dir.write("slow.json", scenario.dump(2));
  json job = tiny_job_json();
  json yaw = job["stages"][3];
  yaw["scenarios"] = json::array({dir.file("slow.json")});
  json altitude = job["stages"][0];
  altitude["scenarios"] = json::array({source_path("configs/scenarios/paper_attitude_steps.json")});
  job["stages"] = second_stage_at_default ? json::array({yaw, altitude}) : json::array({yaw});
  return config::parse_job(job.dump(), dir.file("job.json"), dir.path().string());
}

TEST(FlownSampleTime, GainsJsonAndHeaderStateTheSampleTimeTheFlightsFly) {
  TempDir dir;
  const config::Job job = job_with_sample_time(dir, 0.05, false);
  EXPECT_EQ(job.plant.sample_time, 0.05);
  tuning::TuneOutcome outcome;
  outcome.gains = job.initial_gains;
  EXPECT_EQ(tuning::gains_json(job, outcome)["job"]["sample_time"].get<double>(), 0.05);
  const std::string header = tuning::gains_header(job, outcome);
  EXPECT_NE(header.find("kSampleTime = 0.05;"), std::string::npos) << header;
}

TEST(FlownSampleTime, JobWhoseFlightsMixSampleTimesIsRefusedAtTheEntryThatDiffers) {
  TempDir dir;
  try {
    job_with_sample_time(dir, 0.05, true);
    FAIL() << "a job flying 0.05 s and 0.01 s was accepted";
  } catch (const config::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("/stages/1/scenarios/0: flies at sample time 0.01"), std::string::npos) << message;
    EXPECT_NE(message.find("/stages/0/scenarios/0 flies at 0.05"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace ladrc
