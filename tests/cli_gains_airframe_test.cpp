// Gains carry their airframe (docs/jobs.md, "gains.json"): `simulate` and `report` fly the
// airframe of the gains file, a scenario's own plant keys over it, and say on stderr when a
// scenario flies another sample time or airframe; `validate` tells where a scenario
// overrides the job's airframe and accepts an airframe file; `simulate --job` refuses the
// arguments it cannot use, naming them.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.hpp"

namespace {

using namespace ladrc::testing;
using nlohmann::json;

json shipped(const std::string& relative) { return json::parse(read_text(source_path(relative))); }

// The shipped tuned gains, with an airframe section at 250 Hz (or none).
std::string gains_with_airframe(const TempDir& dir, const std::string& name, const json& airframe) {
  json g = shipped("configs/gains/paper_tuned.json");
  g.erase("airframe");
  if (!airframe.is_null()) g["airframe"] = airframe;
  return dir.write(name, g.dump(2));
}

std::string hover_with_plant(const TempDir& dir, const std::string& name, const json& plant) {
  json s = shipped("configs/scenarios/paper_hover_noise.json");
  if (!plant.is_null()) s["plant"] = plant;
  return dir.write(name, s.dump(2));
}

TEST(CliGainsAirframe, SimulateFliesTheGainsAirframeAsIfTheScenarioSetIt) {
  TempDir dir;
  const std::string with = gains_with_airframe(dir, "with.json", {{"sample_time", 0.004}, {"mass", 1.5}});
  const std::string without = gains_with_airframe(dir, "without.json", nullptr);
  const auto a = run_cli("simulate " + hover_with_plant(dir, "plain.json", nullptr) + " --gains " + with +
                         " --metrics " + dir.file("a.json"));
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(a.output.find("warning"), std::string::npos) << a.output;
  const auto b = run_cli("simulate " + hover_with_plant(dir, "plain.json", {{"sample_time", 0.004}, {"mass", 1.5}}) +
                         " --gains " + without + " --metrics " + dir.file("b.json"));
  ASSERT_EQ(b.exit_code, 0) << b.output;
  json ma = json::parse(read_text(dir.file("a.json"))), mb = json::parse(read_text(dir.file("b.json")));
  ma.erase("gains_source");
  mb.erase("gains_source");
  EXPECT_EQ(ma, mb);
  // And it is another flight than the same gains on Table 1.
  const auto c = run_cli("simulate " + hover_with_plant(dir, "plain.json", nullptr) + " --gains " + without +
                         " --metrics " + dir.file("c.json"));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  json mc = json::parse(read_text(dir.file("c.json")));
  mc.erase("gains_source");
  EXPECT_NE(ma, mc);
}

TEST(CliGainsAirframe, SimulateWarnsWhenTheScenarioFliesAnotherSampleTimeOrAirframe) {
  TempDir dir;
  const std::string gains = gains_with_airframe(dir, "g.json", {{"sample_time", 0.004}});
  const auto r = run_cli("simulate " + hover_with_plant(dir, "own.json", {{"sample_time", 0.01}, {"substeps", 2}}) +
                         " --gains " + gains + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ladrc-tune: warning: gains tuned at Ts = 0.004 s (" + gains +
                          "), scenario paper_hover_noise flies 0.01 s"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("ladrc-tune: warning: scenario paper_hover_noise sets its own plant keys over the airframe "
                          "the gains (" +
                          gains + ") were tuned for: substeps 1 -> 2"),
            std::string::npos)
      << r.output;
  // Built-in gains (and a gains file without an airframe) fly as before, with nothing to say.
  for (const std::string& flags : {std::string(""), " --gains " + gains_with_airframe(dir, "old.json", nullptr)}) {
    const auto plain = run_cli("simulate " + hover_with_plant(dir, "own.json", {{"sample_time", 0.01}}) + flags);
    EXPECT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_EQ(plain.output.find("warning"), std::string::npos) << plain.output;
  }
}

TEST(CliGainsAirframe, ReportWarnsForEachScenarioFlyingAnotherSampleTime) {
  TempDir dir;
  std::filesystem::copy(source_path("configs/scenarios"), dir.file("scenarios"));
  hover_with_plant(dir, "scenarios/paper_hover_noise.json", {{"sample_time", 0.01}});
  const std::string gains = gains_with_airframe(dir, "g.json", {{"sample_time", 0.004}});
  const auto r = run_cli("report --gains " + gains + " --scenarios " + dir.file("scenarios") +
                         " --gnuplot /bin/false --quiet --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: gains tuned at Ts = 0.004 s (" + gains +
                          "), scenario paper_hover_noise flies "
                          "0.01 s"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("scenario paper_disturbance flies"), std::string::npos) << r.output;
}

TEST(CliGainsAirframe, SimulateJobRefusesArgumentsItCannotUseNamingThem) {
  const std::string job = source_path("configs/quick.json");
  expect_refused("simulate --stage altitude", "--stage: only with --job");
  expect_refused("simulate --job " + job + " --stage altitud", "--stage altitud");
  expect_refused("simulate --job " + job + " --stage altitud", "did you mean \"altitude\"");
  expect_refused("simulate " + source_path("configs/scenarios/paper_hover_noise.json") + " --job " + job,
                 "not with --job");
  expect_refused("simulate --job " + job + " --controller pid", "--controller: not with --job");
  expect_refused("simulate --job " + job + " --fault-sweep", "--fault-sweep: not with --job");
  expect_refused("simulate --job /no/such/job.json", "/no/such/job.json");
}

TEST(CliGainsAirframe, SimulateJobWarnsWhenTheGainsWereTunedForAnotherAirframe) {
  TempDir dir;
  const std::string gains = gains_with_airframe(dir, "g.json", {{"mass", 1.5}});
  const auto r = run_cli("simulate --job " + source_path("configs/quick.json") + " --stage yaw --gains " + gains);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ladrc-tune: warning: the gains (" + gains +
                          ") were tuned for another airframe than the job's (mass 1.5 -> 1.731"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("stage yaw: cost "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("stage altitude"), std::string::npos) << r.output;
}

TEST(CliGainsAirframe, SimulateJobDefaultsToTheJobsInitialGainsOnEveryStage) {
  const auto r = run_cli("simulate --job " + source_path("configs/quick.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* stage : {"altitude", "x", "y", "yaw"})
    EXPECT_NE(r.output.find(std::string("stage ") + stage + ": cost "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the job's initial gains (hand_picked)"), std::string::npos) << r.output;
}

TEST(CliGainsAirframe, ValidateNamesTheScenarioTheKeysAndBothValuesOfAnOverride) {
  TempDir dir;
  json job = shipped("configs/quick.json");
  job["plant"] = "quad.json";
  const std::string path = write_job_beside_shipped_scenarios(dir, job.dump(2));
  dir.write("configs/quad.json", json{{"name", "quad"}, {"mass", 1.2}, {"sample_time", 0.01}}.dump());
  json steps = shipped("configs/scenarios/paper_attitude_steps.json");
  steps["plant"] = {{"mass", 1.5}, {"substeps", 2}};
  dir.write("configs/scenarios/paper_attitude_steps.json", steps.dump(2));
  const auto r = run_cli("validate " + path);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("airframe from " + dir.file("configs/quad.json")), std::string::npos) << r.output;
  // The default rotor limit follows the mass (twice the hover thrust): it changes too.
  EXPECT_NE(r.output.find("note: /stages/1/scenarios/1: scenario paper_attitude_steps overrides the job's airframe: "
                          "mass 1.2 -> 1.5, rotor_speed_max "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(", substeps 1 -> 2\n"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("/stages/0/"), std::string::npos) << r.output;
}

TEST(CliGainsAirframe, JobWithABadAirframeFileExitsTwoNamingTheFileAndTheKey) {
  TempDir dir;
  json job = shipped("configs/quick.json");
  job["plant"] = {{"airframe", "quad.json"}, {"mass", 1.0}};
  const std::string path = write_job_beside_shipped_scenarios(dir, job.dump(2));
  expect_refused("validate " + path, "/plant/airframe: airframe file \"quad.json\" not found");
  dir.write("configs/quad.json", R"({"name": "quad", "inertia": 0.01})");
  expect_refused("validate " + path, "/plant/airframe: in quad.json: /inertia: unknown key \"inertia\"");
  expect_refused("tune " + path + " --out " + dir.file("out") + " --quiet", "in quad.json: /inertia");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST(CliGainsAirframe, ValidateAcceptsAnAirframeFileAndNamesTheKeyOfABadOne) {
  TempDir dir;
  const std::string good = dir.write("quad.json", R"({"name": "quad", "mass": 0.9, "sample_time": 0.004})");
  const auto r = run_cli("validate " + good);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("valid airframe \"quad\": m = 0.9 kg, Ts = 0.004 s"), std::string::npos) << r.output;
  const std::string bad = dir.write("bad.json", R"({"name": "quad", "mass": -0.9, "sources": {"mass": 1}})");
  expect_refused("validate " + bad, bad + ":/mass: must be positive");
  expect_refused("validate " + bad, bad + ":/sources/mass: must be a string");
}

// A sample time no flight can be divided into is the gains file's fault, not the scenario's:
// refused at the gains' key before any flight.
TEST(CliGainsAirframe, GainsAirframeWithASampleTimeBeyondASecondIsRefusedAtItsKey) {
  TempDir dir;
  const std::string gains = gains_with_airframe(dir, "g.json", {{"sample_time", 1e300}});
  const auto r = run_cli("simulate " + source_path("configs/scenarios/paper_hover_noise.json") + " --gains " + gains);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("g.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/airframe/sample_time"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("must be at most 1 s"), std::string::npos) << r.output;
}

}  // namespace
