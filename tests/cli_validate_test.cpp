// `ladrc-tune validate`: shipped jobs pass, every problem named with its JSON pointer.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.hpp"

namespace {

using namespace ladrc::testing;
using Json = nlohmann::json;

// configs/quick.json, to be mutated and written back with write_job.
Json paper_job() { return Json::parse(read_text(source_path("configs/quick.json"))); }

std::string write_job(const TempDir& dir, const Json& job) {
  return ladrc::testing::write_job_beside_shipped_scenarios(dir, job.dump(2));
}

TEST(CliValidate, ShippedJobsAreValid) {
  for (const char* job : {"configs/paper.json", "configs/quick.json"}) {
    const auto r = run_cli("validate " + source_path(job));
    EXPECT_EQ(r.exit_code, 0) << job << "\n" << r.output;
  }
}

TEST(CliValidate, ReportsEveryProblemWithItsJsonPointer) {
  TempDir dir;
  Json job = paper_job();
  job["stages"][0]["optimizer"] = {{"swarm_size", -3}};
  job["stages"][1]["loops"][0] = "tehta";
  job["stages"][2]["scenarios"][0] = "scenarios/paper_hover_nosie.json";
  job["stages"][3]["bounds"] = {{"psi", {{"wc", {50, 5}}}}};
  job["optimizer"]["name"] = "hpos";
  job["cots"] = {};
  const std::string path = write_job(dir, job);
  const auto r = run_cli("validate " + path);
  EXPECT_EQ(r.exit_code, 2);
  for (const char* expected :
       {"/stages/0/optimizer/swarm_size: must be an integer in [2, 100000], got -3", "/stages/1/loops/0",
        "did you mean \"theta\"", "/stages/2/scenarios/0", "paper_hover_noise.json", "/stages/3/bounds/psi/wc",
        "inverted", "/optimizer/name", "did you mean \"hpso\"", "/cots", "did you mean \"cost\""}) {
    EXPECT_NE(r.output.find(expected), std::string::npos) << "missing: " << expected << "\n" << r.output;
  }
}

TEST(CliValidate, NegativeSmoothnessAndTiltWeightsExitTwoNamingTheirPointers) {
  TempDir dir;
  Json job = paper_job();
  job["cost"]["smoothness_weight"] = -0.5;
  job["stages"][1]["cost"]["tilt_weight"] = -3;
  const auto r = run_cli("validate " + write_job(dir, job));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const char* expected : {"/cost/smoothness_weight: ", "/stages/1/cost/tilt_weight: "})
    EXPECT_NE(r.output.find(expected), std::string::npos) << "missing: " << expected << "\n" << r.output;
}

TEST(CliValidate, TuneWritesNothingForABadJob) {
  TempDir dir;
  Json job = paper_job();
  job["stages"][0]["loops"] = Json::array();
  const std::string path = write_job(dir, job);
  const auto r = run_cli("tune " + path + " --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/stages/0/loops"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST(CliValidate, ScenarioProblemsNameTheScenarioFile) {
  TempDir dir;
  Json job = paper_job();
  const std::string path = write_job(dir, job);
  dir.write("configs/scenarios/paper_mass_plus30.json", R"({"duration": "long"})");
  const auto r = run_cli("validate " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("paper_mass_plus30.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/duration"), std::string::npos) << r.output;
}

TEST(CliValidate, HeaderNamespaceMustBeAnIdentifier) {
  TempDir dir;
  Json job = paper_job();
  job["header_namespace"] = "g; int evil() { return 1; } namespace x";
  const auto r = run_cli("validate " + write_job(dir, job));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/header_namespace"), std::string::npos) << r.output;
}

}  // namespace
