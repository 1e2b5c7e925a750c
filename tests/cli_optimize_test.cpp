// `ladrc-tune optimize`: run the real binary, check its JSON, its determinism across thread
// counts and its exit codes.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

CliRun run_cli(const std::string& args) {
  // timeout: a regression that hangs (an unbounded run, a stuck NLopt) fails with 124
  // instead of stalling the suite.
  const std::string command = "timeout 60 " + std::string(LADRC_CLI_PATH) + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `ladrc-tune optimize ARGS` refused as bad input: exit code 2, and `named` (the argument at
// fault) in what it prints.
void expect_refused(const std::string& args, const std::string& named) {
  const CliRun r = run_cli("optimize " + args);
  EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
  EXPECT_NE(r.out.find(named), std::string::npos) << args << ": " << r.out;
}

TEST(CliOptimize, PrintsSummaryJsonWhenAskedForJson) {
  const CliRun r =
      run_cli("optimize --problem rastrigin --dim 4 --optimizer hpso --budget 3000 --seed 1 --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"best_cost", "best_x", "evaluations", "stop_reason", "iterations", "history", "optimizer"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["best_x"].size(), 4u);
  EXPECT_EQ(j["evaluations"].get<int>(), 3000);
  EXPECT_EQ(j["stop_reason"].get<std::string>(), "max_evaluations");
  EXPECT_EQ(j["optimizer"].get<std::string>(), "hpso");
}

TEST(CliOptimize, GivesTheSameBestXWhenRunOnOneAndTwoThreads) {
  for (const char* optimizer : {"hpso", "nlopt:GN_CRS2_LM"}) {
    const std::string args =
        std::string("optimize --problem ackley --dim 5 --shift 4 --budget 2500 --seed 9 --json --optimizer ") +
        optimizer;
    const CliRun one = run_cli(args + " --threads 1");
    const CliRun two = run_cli(args + " --threads 2");
    ASSERT_EQ(one.exit_code, 0) << one.out;
    ASSERT_EQ(two.exit_code, 0) << two.out;
    const auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
    EXPECT_EQ(a["best_x"].dump(), b["best_x"].dump()) << optimizer;  // the printed digits are identical
    EXPECT_EQ(a["best_x"].get<std::vector<double>>(), b["best_x"].get<std::vector<double>>()) << optimizer;
  }
}

TEST(CliOptimize, ExitsWithTwoAndNamesTheArgumentWhenArgumentsAreBad) {
  expect_refused("--problem himmelblau --dim 3", "--problem");
  expect_refused("--problem sphere --swarm-size 1 --budget 100", "--swarm-size");
  expect_refused("--problem sphere --optimizer nlopt:XX_NOPE", "--optimizer");
  expect_refused("--problem rosenbrock --dim 1", "--dim");
  expect_refused("--problem sphere --seed -1 --budget 100", "--seed");  // no silent wrap to 2^64 - 1
  expect_refused("--problem sphere --budget -5", "--budget");
}

TEST(CliOptimize, PrintsAHumanSummaryWhenJsonIsNotAsked) {
  const CliRun r =
      run_cli("optimize --problem sphere --dim 3 --optimizer pso --iterations 5 --swarm-size 10 --seed 2 --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("pso: max_iterations"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("after 50 evaluations in 5 iterations"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("best x:"), std::string::npos) << r.out;
}

TEST(CliOptimize, ExitsWithTwoWhenAnIntegerOverflowsOrIsNotAnInteger) {
  // CLI11 saturated 99999999999999999999999 to 2^63 - 1 silently: the run then had no limit.
  for (const char* args :
       {"--budget 99999999999999999999999", "--budget 1e12", "--iterations 99999999999999999999999", "--dim 1.5",
        "--dim 99999999999999999999", "--threads 1x", "--stall -2", "--swarm-size 5.5", "--shift \"\""}) {
    const std::string flag = std::string(args).substr(0, std::string(args).find(' '));
    expect_refused(std::string("--problem sphere ") + args, flag);
  }
}

TEST(CliOptimize, ExitsWithTwoInsteadOfRunningOutOfMemoryWhenDimOrSwarmIsHuge) {
  // --dim 100000 passed and hpso's gradient batch (2 d points of d coordinates, 160 GB) died
  // with std::bad_alloc (exit 1); a swarm of 10^9 particles did the same.
  expect_refused("--problem sphere --dim 100000", "--dim");
  expect_refused("--problem sphere --swarm-size 1000000000", "--swarm-size");
  expect_refused("--problem sphere --dim 1000 --swarm-size 20000", "--swarm-size");
  const CliRun r = run_cli("optimize --problem sphere --dim 1000 --optimizer hpso --budget 4500 --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["evaluations"].get<int>(), 4500);
}

TEST(CliOptimize, ExitsWithTwoAndNamesTheOptimizerWhenNloptRefusesTheProblem) {
  // LN_NEWUOA needs d >= 2; it used to exit 0 with "best_cost": null and an empty best_x.
  expect_refused("--problem sphere --dim 1 --optimizer nlopt:LN_NEWUOA --budget 100 --json", "--optimizer");
  // LN_NEWUOA_BOUND hung (NLopt's MMA subproblem); refused up front.
  expect_refused("--problem rosenbrock --dim 10 --optimizer nlopt:LN_NEWUOA_BOUND --budget 2000", "LN_NEWUOA_BOUND");
}

TEST(CliOptimize, PrintsAFiniteBestCostForEveryOptimiserWhenTheBudgetIsTiny) {
  for (const char* optimizer : {"pso", "hpso", "sd", "nlopt:GN_CRS2_LM", "nlopt:LD_LBFGS", "nlopt:G_MLSL_LDS"}) {
    const CliRun r = run_cli(
        std::string("optimize --problem sphere --dim 10 --budget 3 --threads 1 --json --optimizer ") + optimizer);
    ASSERT_EQ(r.exit_code, 0) << optimizer << ": " << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["best_cost"].is_number()) << optimizer << ": " << j["best_cost"].dump();
    EXPECT_EQ(j["best_x"].size(), 10u) << optimizer;
    EXPECT_LE(j["evaluations"].get<int>(), 3) << optimizer;
    EXPECT_GE(j["evaluations"].get<int>(), 1) << optimizer;
  }
}

}  // namespace
