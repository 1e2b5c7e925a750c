// The job loader (config/job_loader.cpp, stage_loader.cpp, overrides_loader.cpp): what it
// reports, where (the JSON pointer), and that the job and stage levels share one reader of
// the overridable settings.

#include <gtest/gtest.h>

#include <string>

#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "test_support.hpp"

namespace ladrc {
namespace {

using config::Json;
using testing::source_path;

// A valid one-stage job on a shipped scenario.
Json small_job() {
  return Json::parse(R"({
    "name": "small",
    "optimizer": {"name": "hpso", "swarm_size": 8, "iterations": 2},
    "stages": [{"name": "altitude", "loops": ["z", "vz"],
                "scenarios": ["scenarios/paper_hover_noise.json"],
                "cost": {"weights": {"z": 1.0}}}]
  })");
}

// The InputError message of parsing `job`, or "" when it parses.
std::string problems_of(const Json& job) {
  try {
    config::parse_job(job.dump(), "small.json", source_path("configs"));
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JobLoader, ParsesTheSmallJobWithoutProblems) { EXPECT_EQ(problems_of(small_job()), ""); }

TEST(JobLoader, ReportsAnUnknownKeyAsAnEscapedJsonPointer) {
  // RFC 6901: "~" is written "~0" and "/" is written "~1", so the pointer resolves back to
  // the key and not to a key "we" holding "ird~key".
  Json job = small_job();
  job["we/ird~key"] = 1;
  const std::string message = problems_of(job);
  EXPECT_NE(message.find("small.json:/we~1ird~0key: unknown key \"we/ird~key\""), std::string::npos) << message;
  EXPECT_EQ(message.find("/we/ird~key"), std::string::npos) << message;
  EXPECT_EQ(Json::json_pointer("/we~1ird~0key").back(), "we/ird~key");
}

TEST(JobLoader, ReportsAnUnknownKeyOfAStageAndOfItsOverridesAsEscapedJsonPointers) {
  Json job = small_job();
  job["stages"][0]["a/b"] = 1;
  job["stages"][0]["optimizer"] = {{"c~1", 2}};
  const std::string message = problems_of(job);
  EXPECT_NE(message.find("/stages/0/a~1b: unknown key"), std::string::npos) << message;
  EXPECT_NE(message.find("/stages/0/optimizer/c~01: unknown key"), std::string::npos) << message;
}

TEST(JobLoader, ReadsTheSameOverridesAtTheJobAndTheStageLevel) {
  // One reader for both levels: the same mistakes give the same messages under each pointer.
  const Json overrides = Json::parse(R"({
    "cost": {"criterion": "itea", "overshoot_weight": -1},
    "ensemble": {"aggregate": "median"},
    "constraints": {"w0_over_wc_min": -2},
    "fault_processor": {"filter_tau": 11},
    "optimizer": {"swarm_size": 1, "nonsense": true}
  })");
  Json at_job = small_job();
  Json at_stage = small_job();
  for (const auto& [key, value] : overrides.items()) {
    at_job[key] = value;
    at_stage["stages"][0][key] = value;
  }
  const std::string job_message = problems_of(at_job);
  std::string stage_message = problems_of(at_stage);
  ASSERT_NE(job_message, "");
  // The stage's messages are the job's with "/stages/0" in front of each pointer.
  for (std::size_t at = stage_message.find(":/stages/0/"); at != std::string::npos;
       at = stage_message.find(":/stages/0/", at))
    stage_message.erase(at + 1, std::string("/stages/0").size());
  EXPECT_EQ(stage_message, job_message);
  for (const char* pointer : {":/cost/criterion: unknown criterion \"itea\" (did you mean \"itae\"?)",
                              ":/cost/overshoot_weight:", ":/ensemble/aggregate:", ":/constraints/w0_over_wc_min:",
                              ":/fault_processor/filter_tau:", ":/optimizer/swarm_size:", ":/optimizer/nonsense:"})
    EXPECT_NE(job_message.find(pointer), std::string::npos) << pointer << "\n" << job_message;
}

TEST(JobLoader, StageOverridesStartFromTheJobSettings) {
  Json job = small_job();
  job["optimizer"]["budget"] = 77;
  job["stages"][0]["optimizer"] = {{"swarm_size", 6}};
  const config::Job parsed = config::parse_job(job.dump(), "small.json", source_path("configs"));
  ASSERT_EQ(parsed.stages.size(), 1u);
  EXPECT_EQ(parsed.stages[0].optimizer.name, "hpso");
  EXPECT_EQ(parsed.stages[0].optimizer.stop.iterations, 2u);
  EXPECT_EQ(parsed.stages[0].optimizer.stop.budget, 77u);
  EXPECT_EQ(parsed.stages[0].optimizer.pso.swarm_size, 6u);
}

TEST(JobLoader, ReadsSmoothnessAndTiltWeightsAtTheJobLevelAndLetsAStageOverrideThem) {
  Json job = small_job();
  job["cost"] = {{"smoothness_weight", 2.5}, {"tilt_weight", 40.0}};
  const config::Job inherited = config::parse_job(job.dump(), "small.json", source_path("configs"));
  EXPECT_EQ(inherited.stages[0].cost.smoothness_weight, 2.5);
  EXPECT_EQ(inherited.stages[0].cost.tilt_weight, 40.0);
  job["stages"][0]["cost"]["tilt_weight"] = 7.0;
  const config::Job overridden = config::parse_job(job.dump(), "small.json", source_path("configs"));
  EXPECT_EQ(overridden.stages[0].cost.smoothness_weight, 2.5);
  EXPECT_EQ(overridden.stages[0].cost.tilt_weight, 7.0);
  // Unnamed, they stay 0: a job without them scores as before.
  const config::Job plain = config::parse_job(small_job().dump(), "small.json", source_path("configs"));
  EXPECT_EQ(plain.stages[0].cost.smoothness_weight, 0.0);
  EXPECT_EQ(plain.stages[0].cost.tilt_weight, 0.0);
}

TEST(JobLoader, ReadsSmoothnessAxesPerStageAndCountsAllFourWhenUnnamed) {
  Json job = small_job();
  job["stages"][0]["cost"]["smoothness_axes"] = {"yaw", "thrust"};
  const config::Job parsed = config::parse_job(job.dump(), "small.json", source_path("configs"));
  EXPECT_EQ(parsed.stages[0].cost.smoothness_axes, (std::array<bool, 4>{true, false, false, true}));
  const config::Job plain = config::parse_job(small_job().dump(), "small.json", source_path("configs"));
  EXPECT_EQ(plain.stages[0].cost.smoothness_axes, (std::array<bool, 4>{true, true, true, true}));
}

TEST(JobLoader, NamesAnUnknownRepeatedOrMissingSmoothnessAxisByItsPointer) {
  Json job = small_job();
  job["cost"] = {{"smoothness_axes", {"thrust", "rol", "thrust", 3}}};
  const std::string message = problems_of(job);
  EXPECT_NE(message.find("small.json:/cost/smoothness_axes/1: unknown command axis \"rol\""), std::string::npos)
      << message;
  EXPECT_NE(message.find("did you mean \"roll\""), std::string::npos) << message;
  EXPECT_NE(message.find("small.json:/cost/smoothness_axes/2: names thrust twice"), std::string::npos) << message;
  EXPECT_NE(message.find("small.json:/cost/smoothness_axes/3: must be the name of a command axis"), std::string::npos)
      << message;
  Json empty = small_job();
  empty["stages"][0]["cost"]["smoothness_axes"] = Json::array();
  EXPECT_NE(problems_of(empty).find("small.json:/stages/0/cost/smoothness_axes: must name at least one"),
            std::string::npos)
      << problems_of(empty);
}

TEST(JobLoader, NamesANegativeSmoothnessOrTiltWeightByItsPointer) {
  Json job = small_job();
  job["cost"] = {{"smoothness_weight", -1.0}};
  job["stages"][0]["cost"]["tilt_weight"] = "steep";
  const std::string message = problems_of(job);
  EXPECT_NE(message.find("small.json:/cost/smoothness_weight:"), std::string::npos) << message;
  EXPECT_NE(message.find("small.json:/stages/0/cost/tilt_weight:"), std::string::npos) << message;
}

TEST(JobLoader, NamesAnOptimizerIssueByTheJobKeyOfItsField) {
  // validate() names fields after the struct ("stop.iterations"); the struct fields carry the
  // job's key names, so the message points at the key the user wrote.
  Json job = small_job();
  job["optimizer"] = {{"iterations", 0}, {"budget", 0}};
  const std::string message = problems_of(job);
  EXPECT_NE(message.find(":/optimizer/iterations: iterations or budget must be > 0"), std::string::npos) << message;
}

TEST(JobLoader, ListsTheAcceptedNamesOfAnUnknownEnumValue) {
  Json job = small_job();
  job["eso"] = "bilinear";
  job["cost"] = {{"criterion", "quadratic"}};
  job["ensemble"] = {{"aggregate", "everything"}};
  job["stages"][0]["loops"] = {"z", "altitude"};
  const std::string message = problems_of(job);
  for (const char* expected :
       {":/eso: unknown ESO discretisation \"bilinear\"; expected one of zoh euler",
        ":/cost/criterion: unknown criterion \"quadratic\"; expected one of itae iae ise itse",
        ":/ensemble/aggregate: unknown aggregate \"everything\"; expected one of mean worst cvar",
        ":/stages/0/loops/1: unknown loop \"altitude\"; expected one of x y z vx vy vz theta phi psi"})
    EXPECT_NE(message.find(expected), std::string::npos) << expected << "\n" << message;
}

}  // namespace
}  // namespace ladrc
