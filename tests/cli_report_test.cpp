// `ladrc-tune report` as a reviewer runs it: the shipped gains give a report with every
// figure and the claims table in a few seconds; without gnuplot the tables are still
// written and the report says so; bad input exits 2 naming the argument and writes nothing.

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.hpp"

namespace {

using namespace ladrc::testing;
namespace fs = std::filesystem;

const char* kFigures[] = {"fig06_yaw_optimisation", "fig07_attitude_steps",       "fig08_hover_noise",
                          "fig09_disturbance",      "fig10_parameter_robustness", "fig11_rotor_fault",
                          "fig12_ellipse_fault",    "fig13_control_inputs"};

bool have_gnuplot() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

TEST(CliReport, WithoutGnuplotWritesEveryTableAndSaysSo) {
  TempDir dir;
  const std::string out = dir.file("rep");
  const auto r = run_cli("report --gains " + source_path("configs/gains/paper_tuned.json") + " --out " + out +
                         " --gnuplot /nonexistent/gnuplot");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("gnuplot not found"), std::string::npos) << r.output;
  const std::string md = read_text(out + "/report.md");
  EXPECT_NE(md.find("gnuplot was not found"), std::string::npos);
  EXPECT_NE(md.find("## Claims, paper against ours"), std::string::npos);
  for (const char* paper : {"10 %", "7.56 %", "7.48 %", "≤ 2 s", "< 0.07 rad", "≤ 8 s", "'basically coincide'"}) {
    EXPECT_NE(md.find(paper), std::string::npos) << paper;
  }
  EXPECT_EQ(md.find("!["), std::string::npos) << "no image link without a picture";
  const std::string csv = read_text(out + "/claims.csv");
  EXPECT_EQ(csv.rfind("figure,claim,paper,ladrc_tdc,ladrc,pid,verdict,rule,note\n", 0), 0u);
  for (const char* f : kFigures) {
    EXPECT_TRUE(fs::exists(out + "/data/" + f + ".dat")) << f;
    EXPECT_TRUE(fs::exists(out + "/plots/" + f + ".gp")) << f;
    EXPECT_FALSE(fs::exists(out + "/" + f + ".png")) << f;
  }
}

TEST(CliReport, WithGnuplotDrawsOnePngPerFigureLinkedFromTheMarkdown) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed (scripts/deps.sh installs gnuplot-nox)";
  TempDir dir;
  const std::string out = dir.file("rep");
  const std::string md_path = dir.file("reproduction.md");
  const auto r = run_cli("report --out " + out + " --markdown " + md_path + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.output.empty()) << r.output;
  const std::string md = read_text(md_path);
  for (const char* f : kFigures) {
    EXPECT_GT(fs::file_size(out + "/" + f + ".png"), 10000u) << f;
    EXPECT_NE(md.find(std::string("](rep/") + f + ".png)"), std::string::npos) << f;
    EXPECT_FALSE(fs::exists(out + "/" + f + ".png.tmp")) << f;
  }
  EXPECT_NE(md.find("8 of 8 drawn"), std::string::npos);
  EXPECT_NE(md.find("configs/gains/paper_tuned.history.csv"), std::string::npos) << "default history beside the gains";
}

TEST(CliReport, BadInputExitsTwoNamingTheArgumentAndWritesNothing) {
  TempDir dir;
  const std::string out = dir.file("rep");
  const std::string bad =
      dir.write("bad.json", R"({"format": "ladrc-gains", "version": 1, "controllers": {"psi": {"b0": -1}}})");
  auto r = run_cli("report --gains " + bad + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--gains"), std::string::npos) << r.output;
  r = run_cli("report --gains " + dir.file("missing.json") + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string history = dir.write("h.csv", "not,a,history\n");
  r = run_cli("report --history " + history + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--history"), std::string::npos) << r.output;
  r = run_cli("report --retune --gains " + source_path("configs/gains/paper_tuned.json") + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--retune"), std::string::npos) << r.output;
  r = run_cli("report --scenarios " + dir.file("nowhere") + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--scenarios"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
