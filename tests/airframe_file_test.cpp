// A job's airframe of record (config/airframe_file.hpp, docs/jobs.md "Plant"): its "plant" as
// an airframe file or as {"airframe": PATH, ...keys}, every flight starting from it, a
// scenario's own plant keys over it key by key (and listed for validate), and the airframe
// file's problems named by file and key.

#include "config/airframe_file.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "tune_test_support.hpp"

namespace ladrc {
namespace {

using namespace ladrc::testing;
using nlohmann::json;

json airframe_json() {
  return {{"name", "test quad"},
          {"description", "a 0.9 kg quadrotor flown at 250 Hz"},
          {"sources", {{"mass", "scale"}}},
          {"mass", 0.9},
          {"sample_time", 0.004},
          {"inertia_z", 0.01}};
}

// quick.json's yaw stage alone on the shipped attitude steps (no plant keys), with `plant`.
config::Job job_with_plant(const TempDir& dir, const json& plant, const json& scenario_plant = nullptr) {
  json scenario = json::parse(read_text(source_path("configs/scenarios/paper_attitude_steps.json")));
  if (!scenario_plant.is_null()) scenario["plant"] = scenario_plant;
  dir.write("steps.json", scenario.dump(2));
  json job = tiny_job_json();
  json yaw = job["stages"][3];
  yaw["scenarios"] = json::array({"steps.json"});
  job["stages"] = json::array({yaw});
  job["plant"] = plant;
  return config::parse_job(job.dump(), dir.file("job.json"), dir.path().string());
}

std::string refusal(const TempDir& dir, const json& plant) {
  try {
    job_with_plant(dir, plant);
  } catch (const config::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "plant " << plant.dump() << " was accepted";
  return "";
}

TEST(AirframeFile, JobNamingAnAirframeFileFliesItsKeysOnEveryFlightAndRecordsTheFile) {
  TempDir dir;
  dir.write("quad.json", airframe_json().dump());
  const config::Job job = job_with_plant(dir, "quad.json");
  EXPECT_EQ(job.plant.mass, 0.9);
  EXPECT_EQ(job.plant.sample_time, 0.004);
  EXPECT_EQ(job.plant.inertia_x, plant::QuadrotorParams{}.inertia_x);  // Table 1 under the file
  for (const config::StageScenarioSpec& f : job.stages[0].scenarios) {
    EXPECT_EQ(f.plant.mass, 0.9);
    EXPECT_EQ(f.plant.sample_time, 0.004);
  }
  EXPECT_EQ(job.airframe_source, dir.file("quad.json"));
  bool recorded = false;
  for (const config::InputFile& f : job.inputs) recorded |= f.path == dir.file("quad.json");
  EXPECT_TRUE(recorded) << "a resume could not refuse a changed airframe file";
  EXPECT_TRUE(job.plant_overrides.empty());
}

TEST(AirframeFile, JobPlantKeysOverrideTheFileKeyByKey) {
  TempDir dir;
  dir.write("quad.json", airframe_json().dump());
  const config::Job job = job_with_plant(dir, {{"airframe", "quad.json"}, {"mass", 1.1}});
  EXPECT_EQ(job.plant.mass, 1.1);
  EXPECT_EQ(job.plant.sample_time, 0.004);
  EXPECT_EQ(job.plant.inertia_z, 0.01);
}

TEST(AirframeFile, ScenarioPlantKeysOverrideTheJobsAirframeAndAreListedWithBothValues) {
  TempDir dir;
  dir.write("quad.json", airframe_json().dump());
  const config::Job job = job_with_plant(dir, "quad.json", {{"substeps", 4}, {"sample_time", 0.004}});
  EXPECT_EQ(job.stages[0].scenarios[0].plant.substeps, 4);
  EXPECT_EQ(job.stages[0].scenarios[0].plant.mass, 0.9);
  ASSERT_EQ(job.plant_overrides.size(), 1u);
  const config::PlantOverride& o = job.plant_overrides[0];
  EXPECT_EQ(o.at, "/stages/0/scenarios/0");
  EXPECT_EQ(o.scenario, "paper_attitude_steps");
  EXPECT_EQ(o.keys, std::vector<std::string>{"substeps"});  // the same sample time is no override
  EXPECT_EQ(o.changes, "substeps 1 -> 4");
}

TEST(AirframeFile, ScenarioSettingAnotherSampleTimeThanTheAirframeIsRefusedAtItsEntry) {
  TempDir dir;
  dir.write("quad.json", airframe_json().dump());
  try {
    job_with_plant(dir, "quad.json", {{"sample_time", 0.01}});
    FAIL() << "a scenario at 0.01 s in a job at 0.004 s was accepted";
  } catch (const config::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("/stages/0/scenarios/0: scenario paper_attitude_steps sets plant.sample_time 0.01 s, but "
                           "the job's airframe flies 0.004 s"),
              std::string::npos)
        << message;
  }
}

TEST(AirframeFile, BadAirframeFilesAreRefusedNamingTheFileAndTheKey) {
  TempDir dir;
  EXPECT_NE(refusal(dir, "missing.json").find("/plant: airframe file \"missing.json\" not found"), std::string::npos);
  dir.write("array.json", "[1, 2]");
  EXPECT_NE(refusal(dir, "array.json").find("/plant: in array.json: /: must be an object"), std::string::npos);
  json typo = airframe_json();
  typo["mas"] = 1.0;
  dir.write("typo.json", typo.dump());
  EXPECT_NE(refusal(dir, "typo.json").find("in typo.json: /mas: unknown key \"mas\" (did you mean \"mass\"?)"),
            std::string::npos);
  json bad_value = airframe_json();
  bad_value["mass"] = -1.0;
  dir.write("negative.json", bad_value.dump());
  EXPECT_NE(refusal(dir, {{"airframe", "negative.json"}}).find("/plant/airframe: in negative.json: /mass:"),
            std::string::npos);
  json sources = airframe_json();
  sources["sources"] = "a book";
  dir.write("sources.json", sources.dump());
  EXPECT_NE(refusal(dir, "sources.json").find("in sources.json: /sources: must be an object"), std::string::npos);
  sources["sources"] = {{"mass", 3}};
  dir.write("sources.json", sources.dump());
  EXPECT_NE(refusal(dir, "sources.json").find("in sources.json: /sources/mass: must be a string"), std::string::npos);
  EXPECT_NE(refusal(dir, 3).find("/plant: must be an object of plant keys or an airframe file path"),
            std::string::npos);
  EXPECT_NE(refusal(dir, {{"airframe", 3}}).find("/plant/airframe: must be an airframe file path"), std::string::npos);
}

TEST(AirframeFile, AirframeIsToldFromAJobByItsKeys) {
  EXPECT_TRUE(config::looks_like_airframe(airframe_json()));
  EXPECT_FALSE(config::looks_like_airframe(tiny_job_json()));
  EXPECT_FALSE(config::looks_like_airframe(json{{"name", "a job without stages"}}));
  EXPECT_FALSE(config::looks_like_airframe(json{{"mass", 1.0}, {"plant", json::object()}}));
}

}  // namespace
}  // namespace ladrc
