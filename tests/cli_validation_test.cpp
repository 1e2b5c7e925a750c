// `ladrc-tune tune` with validation (docs/jobs.md, "Validation") as a user runs it: a bad
// validation.noise_seeds is refused with its JSON pointer and exit 2 before anything is
// written; where the final gains validate worse than the job-initial gains, tune warns and
// metrics.json says so; the progress log carries the validated costs.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test_support.hpp"

namespace ladrc::testing {
namespace {

using Json = nlohmann::json;

TEST(CliValidation, BadNoiseSeedsExitTwoWithThePointerAndWriteNothing) {
  TempDir dir;
  Json job = Json::parse(read_text(source_path("configs/quick.json")));
  job["validation"] = {{"noise_seeds", {5, 1}}};  // 1: the noisy hover's training seed
  const std::string path = write_job_beside_shipped_scenarios(dir, job.dump());
  expect_refused("validate " + path, "/validation/noise_seeds/1");
  expect_refused("tune " + path + " --out " + dir.file("out") + " --quiet", "/validation/noise_seeds/1");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
  job["validation"] = {{"noise_seeds", -2}};
  write_job_beside_shipped_scenarios(dir, job.dump());
  expect_refused("validate " + path, "/validation/noise_seeds");
}

// Two stages on the noisy hover without the no-regression guard: the second tunes the
// altitude loops again for rotor effort alone, which leaves the first stage's altitude
// tracking far worse than with the hand-picked gains.
const char* kUndoingJob = R"({
  "name": "undoing", "no_regression": {"weight": 0},
  "optimizer": {"name": "hpso", "swarm_size": 6, "iterations": 3},
  "validation": {"noise_seeds": 5},
  "stages": [
    {"name": "alt", "loops": ["z", "vz"], "scenarios": ["scenarios/paper_hover_noise.json"],
     "cost": {"weights": {"z": 1.0}}},
    {"name": "lazy", "loops": ["z", "vz"], "scenarios": ["scenarios/paper_hover_noise.json"],
     "cost": {"weights": {"z": 1e-6}, "effort_weight": 100}}]})";

TEST(CliValidation, WarnsWhereTheFinalGainsValidateWorseThanTheJobInitialGains) {
  TempDir dir;
  const std::string path = write_job_beside_shipped_scenarios(dir, kUndoingJob);
  const CommandResult r = run_cli("tune " + path + " --out " + dir.file("out") + " --quiet --threads 2 --log-jsonl " +
                                  dir.file("log.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: stage alt, scenario paper_hover_noise: the final gains validate worse than the "
                          "job-initial gains"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("stage lazy"), std::string::npos) << r.output;
  const Json v = Json::parse(read_text(dir.file("out/metrics.json")))["validation"];
  ASSERT_EQ(v["worse_than_job_initial"].size(), 1u) << v.dump(1);
  EXPECT_EQ(v["worse_than_job_initial"][0]["stage"], "alt");
  EXPECT_EQ(v["worse_than_job_initial"][0]["scenario"], "paper_hover_noise");
  EXPECT_GT(v["worse_than_job_initial"][0]["final_mean"].get<double>(),
            v["worse_than_job_initial"][0]["job_initial_mean"].get<double>());
  EXPECT_EQ(v["seeds"], Json::array({1000001, 1000002, 1000003, 1000004, 1000005}));
  EXPECT_NE(read_text(dir.file("out/table.md")).find("validate worse than the job-initial gains"), std::string::npos);

  // The progress log: each stage's end with its validated costs, and the run's end.
  std::istringstream log(read_text(dir.file("log.jsonl")));
  int stage_ends = 0, run_ends = 0;
  for (std::string line; std::getline(log, line);) {
    const Json j = Json::parse(line);
    if (j["event"] == "stage_end") {
      ++stage_ends;
      EXPECT_TRUE(j["validated_after"].is_number()) << line;
      EXPECT_TRUE(j["validated_job_initial"].is_number()) << line;
    } else if (j["event"] == "run_end") {
      ++run_ends;
      ASSERT_EQ(j["stages"].size(), 2u) << line;
      EXPECT_TRUE(j["stages"][0]["validated"].is_number()) << line;
      EXPECT_TRUE(j["stages"][0]["train_cost"].is_number()) << line;
      EXPECT_EQ(j["worse_than_job_initial"], Json::array({"alt/paper_hover_noise"})) << line;
    }
  }
  EXPECT_EQ(stage_ends, 2);
  EXPECT_EQ(run_ends, 1);
}

}  // namespace
}  // namespace ladrc::testing
