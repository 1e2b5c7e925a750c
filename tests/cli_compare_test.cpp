// `ladrc-tune compare` as someone benchmarking optimisers runs it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "compare/convergence_axis.hpp"
#include "test_support.hpp"

namespace {

using namespace ladrc::testing;

TEST(CliCompare, WritesStatisticsForEveryOptimiserAtEqualBudget) {
  TempDir dir;
  const auto r = run_cli("compare " + source_path("configs/quick.json") +
                         " --stage yaw --optimizers hpso,nlopt:GN_CRS2_LM --seeds 2 --budget 120 --quiet --out " +
                         dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(read_text(dir.file("out/compare.json")));
  EXPECT_EQ(report["stage"], "yaw");
  ASSERT_EQ(report["statistics"].size(), 2u);
  for (const auto& s : report["statistics"]) {
    EXPECT_LE(s["best"].get<double>(), s["median"].get<double>());
    EXPECT_LE(s["median"].get<double>(), s["worst"].get<double>());
    EXPECT_EQ(s["runs"], 2);
  }
  ASSERT_EQ(report["runs"].size(), 4u);
  for (const auto& run : report["runs"]) EXPECT_LE(run["evaluations"].get<int>(), 120);
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/compare.md")));
  const std::string csv = read_text(dir.file("out/convergence.csv"));
  EXPECT_EQ(csv.rfind("evaluations,hpso,nlopt:GN_CRS2_LM\n", 0), 0u);
}

TEST(CliCompare, PlotScriptGivesEveryLineItsOwnStyle) {
  // Nine optimisers: more lines than gnuplot has default colours, so the ninth must differ
  // from the first by its dash.
  TempDir dir;
  const auto r = run_cli("compare " + source_path("configs/quick.json") +
                         " --stage yaw --optimizers hpso,pso,sd,nlopt:GN_CRS2_LM,nlopt:GN_ISRES,nlopt:LN_BOBYQA,"
                         "nlopt:GN_DIRECT_L,nlopt:LN_SBPLX,nlopt:LN_NELDERMEAD --seeds 1 --budget 60 --quiet"
                         " --threads 1 --out " +
                         dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string gp = read_text(dir.file("out/convergence.gp"));
  EXPECT_NE(gp.find("lc 1 dt 1 title 'hpso'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("lc 1 dt 2 title 'nlopt:LN_NELDERMEAD'"), std::string::npos) << gp;
}

TEST(CliCompare, SameSeedsGiveTheSameStatisticsOnOneAndTwoThreads) {
  TempDir dir;
  const std::string base =
      "compare " + source_path("configs/quick.json") + " --stage yaw --optimizers pso --seeds 2 --budget 60 --quiet";
  ASSERT_EQ(run_cli(base + " --threads 1 --out " + dir.file("one")).exit_code, 0);
  ASSERT_EQ(run_cli(base + " --threads 2 --out " + dir.file("two")).exit_code, 0);
  const auto one = nlohmann::json::parse(read_text(dir.file("one/compare.json")));
  const auto two = nlohmann::json::parse(read_text(dir.file("two/compare.json")));
  for (std::size_t i = 0; i < one["runs"].size(); ++i)
    EXPECT_EQ(one["runs"][i]["best_cost"], two["runs"][i]["best_cost"]);
}

TEST(CliCompare, BadArgumentsExitTwoNamingThemAndWriteNothing) {
  TempDir dir;
  const std::string job = source_path("configs/quick.json");
  for (const std::string& args :
       {std::string(" --optimizers hpso,nlopt:NOPE"), std::string(" --optimizers hpso,,pso"), std::string(" --seeds 0"),
        std::string(" --budget -4"), std::string(" --stage nope")}) {
    const auto r = run_cli("compare " + job + args + " --quiet --out " + dir.file("out"));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out"))) << args;
  }
  const auto r = run_cli("compare " + job + " --optimizers hpso,nlopt:NOPE --out " + dir.file("out"));
  EXPECT_NE(r.output.find("nlopt:NOPE"), std::string::npos) << r.output;
}

TEST(CliCompare, AMethodRefusingTheProblemExitsTwoNamingTheOptimiser) {
  // LN_NEWUOA needs two dimensions or more: NLopt refuses a one-dimensional problem with
  // INVALID_ARGS once the run starts, which is the argument's fault, not an internal error.
  TempDir dir;
  const auto r = run_cli(
      "compare --problem sphere --dim 1 --optimizers pso,nlopt:LN_NEWUOA --seeds 1 --budget 40 "
      "--quiet --out " +
      dir.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--optimizers nlopt:LN_NEWUOA: "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out") + "/compare.json"));
}

}  // namespace
