// `simulate --job JOB.json --stage NAME --gains DIR/gains.json` prints, for the gains `tune`
// wrote, exactly the stage's "cost_final" of metrics.json: both come from
// tuning/stage_cost.hpp, and this checks that the command line reaches the same number.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tune_test_support.hpp"

namespace {

using namespace ladrc::testing;
using nlohmann::json;

TEST(CliSimulateJob, StageCostOfTheTunedGainsEqualsMetricsJsonsFinalCostToTheBit) {
  TempDir dir;
  const std::string job = write_job_beside_shipped_scenarios(dir, tiny_job_json().dump(2));
  const std::string out = dir.file("out");
  const auto tuned = run_cli("tune " + job + " --out " + out + " --threads 2 --quiet");
  ASSERT_EQ(tuned.exit_code, 0) << tuned.output;
  const json metrics = json::parse(read_text(out + "/metrics.json"));
  ASSERT_EQ(metrics["stages"].size(), 4u);
  for (const json& stage : metrics["stages"]) {
    const std::string name = stage["stage"].get<std::string>();
    const auto r = run_cli("simulate --job " + job + " --stage " + name + " --gains " + out + "/gains.json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string marker = "stage " + name + ": cost ";
    const std::size_t at = r.output.find(marker);
    ASSERT_NE(at, std::string::npos) << r.output;
    const double printed = std::stod(r.output.substr(at + marker.size()));
    EXPECT_EQ(printed, stage["cost_final"].get<double>()) << name << "\n" << r.output;
    EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;  // the job's own airframe
  }
  // Without --gains: the job's initial gains, metrics.json's "cost_job_initial".
  const auto initial = run_cli("simulate --job " + job);
  ASSERT_EQ(initial.exit_code, 0) << initial.output;
  for (const json& stage : metrics["stages"]) {
    const std::string marker = "stage " + stage["stage"].get<std::string>() + ": cost ";
    const std::size_t at = initial.output.find(marker);
    ASSERT_NE(at, std::string::npos) << initial.output;
    EXPECT_EQ(std::stod(initial.output.substr(at + marker.size())), stage["cost_job_initial"].get<double>());
  }
}

}  // namespace
