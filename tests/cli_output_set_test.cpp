// report's and compare's outputs land as a set (issue 17, points 2 and 3), as tune's do
// (tests/output_safety_test.cpp): after SIGKILL at any moment the output directory holds the
// whole previous report or the whole new one; an output name occupied by what the report does
// not replace is refused before any flight; gnuplot draws only inside a directory private to
// the run, so a link planted at a name it used to write through is never followed.
// Links are made only inside each test's own temporary directory.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "output/staged_directory.hpp"
#include "test_support.hpp"

namespace ladrc {
namespace {

namespace fs = std::filesystem;
using namespace ladrc::testing;

using Tree = std::map<std::string, std::string>;  // relative path -> bytes

Tree tree_of(const fs::path& root) {
  Tree tree;
  if (!fs::exists(root)) return tree;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const fs::path relative = e.path().lexically_relative(root);
    // What readers open: a set's names (links through .current), not its generations.
    if (relative.begin()->string().front() == '.') continue;
    if (e.is_regular_file()) tree[relative.string()] = read_text(e.path().string());
  }
  return tree;
}

std::vector<std::string> report_arguments(const std::string& gains, const std::string& out) {
  return {"report", "--gains", gains, "--gnuplot", "/nonexistent/gnuplot", "--quiet", "--out", out};
}

std::string command_of(const std::vector<std::string>& arguments) {
  std::string c;
  for (const std::string& a : arguments) c += (c.empty() ? "" : " ") + a;
  return c;
}

TEST(CliOutputSet, ReportKilledAtAnyMomentLeavesTheWholePreviousOrTheWholeNewReport) {
  TempDir dir;
  // One --out throughout: report.md names it.
  const std::string out = dir.file("out");
  const std::vector<std::string> previous = report_arguments(source_path("configs/gains/hand_picked.json"), out);
  const std::vector<std::string> next = report_arguments(source_path("configs/gains/paper_tuned.json"), out);
  std::vector<Tree> trees;
  for (const auto& arguments : {previous, next}) {
    ASSERT_EQ(run_cli(command_of(arguments)).exit_code, 0);
    trees.push_back(tree_of(out));
  }
  ASSERT_NE(trees[0], trees[1]);
  const bool have_strace = std::system("strace -V > /dev/null 2>&1") == 0;
  // The exchange itself (strace: SIGKILL on entry to renameat2), then kills at random times
  // over the run (~0.7 s here).
  std::vector<int> kills;
  if (have_strace) kills.push_back(0);
  for (int ms : {100, 250, 400, 550, 700}) kills.push_back(ms);
  std::mt19937 random(23);
  std::set<int> seen;
  for (const int ms : kills) {
    ASSERT_EQ(run_cli(command_of(previous)).exit_code, 0);
    int status = 0;
    const pid_t pid = ms == 0 ? start_cli({"strace", "-f", "-qq", "-o", out + ".strace", "-e", "trace=renameat2", "-e",
                                           "inject=renameat2:signal=SIGKILL:when=1"},
                                          next, out + ".log")
                              : start_cli({}, next, out + ".log");
    ASSERT_GT(pid, 0);
    if (ms > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(ms / 2, ms)(random)));
      kill(pid, SIGKILL);
    }
    waitpid(pid, &status, 0);
    const Tree now = tree_of(out);
    const int held = now == trees[0] ? 0 : now == trees[1] ? 1 : -1;
    EXPECT_NE(held, -1) << "a mix or a partial report after the kill at " << ms << " ms";
    seen.insert(held);
    // The next run removes the stage the killed one left and lands whole.
    ASSERT_EQ(run_cli(command_of(next)).exit_code, 0);
    EXPECT_EQ(tree_of(out), trees[1]);
    for (const auto& e : fs::directory_iterator(dir.path()))
      EXPECT_NE(e.path().filename().string().rfind(".out.staged-", 0), 0u) << "a stage left beside --out";
  }
  if (have_strace) {
    EXPECT_TRUE(seen.count(0)) << "killed at the exchange, the previous report must remain";
  }
}

TEST(CliOutputSet, ReportRefusesAnOutputThatIsNotOursBeforeAnyFlightAndLeavesItAsItWas) {
  TempDir dir;
  const std::string outside = dir.write("outside.csv", "not the report's");
  fs::create_directories(dir.path() / "rep");
  fs::create_symlink(outside, dir.path() / "rep" / "claims.csv");
  const auto started = std::chrono::steady_clock::now();
  const auto r = run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out " + dir.file("rep"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("claims.csv: exists and is a symbolic link"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir.path() / "rep" / "claims.csv"));
  EXPECT_EQ(read_text(outside), "not the report's");
  EXPECT_FALSE(fs::exists(dir.path() / "rep" / "report.md"));
  EXPECT_LT(seconds, 30.0) << "refused, not flown";  // generous: a loaded machine
  // The working directory is refused too: it would be replaced whole under the user's shell.
  const auto here = run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out .");
  EXPECT_EQ(here.exit_code, 2) << here.output;
  EXPECT_NE(here.output.find("working directory"), std::string::npos) << here.output;
}

TEST(CliOutputSet, ReportKeepsWhatItDoesNotWriteInItsOut) {
  TempDir dir;
  const std::string out = dir.file("rep");
  fs::create_directories(out);
  const std::string ignore = dir.write("rep/.gitignore", "data/\n");
  ASSERT_EQ(run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out " + out).exit_code, 0);
  EXPECT_EQ(read_text(ignore), "data/\n");
  EXPECT_TRUE(fs::exists(out + "/claims.csv"));
}

TEST(CliOutputSet, PlotsAreDrawnInADirectoryOfTheRunsOwnNeverThroughAPlantedLink) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  TempDir dir;
  const std::string victim = dir.write("victim", "someone else's file\n");
  // The names earlier versions had gnuplot write through, planted before the runs.
  fs::create_directories(dir.path() / "cmp");
  fs::create_symlink(victim, dir.path() / "cmp" / "convergence.png.tmp");
  const auto c = run_cli("compare " + source_path("configs/quick.json") +
                         " --stage yaw --optimizers pso --seeds 2 --budget 64 --quiet --out " + dir.file("cmp"));
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_GT(fs::file_size(dir.path() / "cmp" / "convergence.png"), 1000u);
  fs::create_directories(dir.path() / "rep");
  fs::create_symlink(victim, dir.path() / "rep" / "fig06_yaw_optimisation.png.tmp");
  const auto r = run_cli("report --quiet --out " + dir.file("rep"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(fs::file_size(dir.path() / "rep" / "fig06_yaw_optimisation.png"), 10000u);
  EXPECT_EQ(read_text(victim), "someone else's file\n");
  EXPECT_TRUE(fs::is_symlink(dir.path() / "cmp" / "convergence.png.tmp")) << "not ours: left alone";
  EXPECT_TRUE(fs::is_symlink(dir.path() / "rep" / "fig06_yaw_optimisation.png.tmp"));
}

TEST(CliOutputSet, CompareKilledAtItsCommitLeavesThePreviousSetAndANextRunLandsWhole) {
  if (std::system("strace -V > /dev/null 2>&1") != 0) GTEST_SKIP() << "strace not installed";
  TempDir dir;
  const std::string out = dir.file("cmp");
  const auto arguments = [&](int budget) {
    return std::vector<std::string>{"compare",
                                    source_path("configs/quick.json"),
                                    "--stage",
                                    "yaw",
                                    "--optimizers",
                                    "pso",
                                    "--seeds",
                                    "1",
                                    "--budget",
                                    std::to_string(budget),
                                    "--quiet",
                                    "--out",
                                    out};
  };
  ASSERT_EQ(run_cli(command_of(arguments(16))).exit_code, 0);
  const Tree previous = tree_of(out);
  ASSERT_TRUE(fs::is_symlink(out + "/compare.json")) << "a set: each name a link into the committed generation";
  int status = 0;
  // The commit is the rename of a new link over .current: killed on entry to it.
  const pid_t pid = start_cli({"strace", "-f", "-qq", "-o", out + ".strace", "-e", "trace=renameat", "-e",
                               "inject=renameat:signal=SIGKILL:when=1"},
                              arguments(24), out + ".log");
  ASSERT_GT(pid, 0);
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0));
  EXPECT_EQ(tree_of(out), previous);
  ASSERT_EQ(run_cli(command_of(arguments(24))).exit_code, 0);
  const Tree next = tree_of(out);
  EXPECT_NE(next, previous);
  std::size_t generations = 0;
  for (const auto& e : fs::directory_iterator(out)) generations += e.path().filename().string().rfind(".gen-", 0) == 0;
  EXPECT_EQ(generations, 1u) << "the killed run's generation is removed by the next";
}

TEST(CliOutputSet, ASecondReportOnTheSameOutExitsTwoNamingTheFirstsPid) {
  TempDir dir;
  const std::string out = dir.file("rep");
  ASSERT_EQ(run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out " + out).exit_code, 0);
  const Tree before = tree_of(out);
  const output::StagedDirectory first(
      out, "--out", [](const fs::path&) { return false; });  // a report in progress, as far as --out can tell
  const auto r = run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another ladrc-tune run (pid " + std::to_string(::getpid()) + ")"), std::string::npos)
      << r.output;
  EXPECT_EQ(tree_of(out), before);
}

TEST(CliOutputSet, ANewReportDropsItsOwnEarlierOutputsItDoesNotWriteAgain) {
  TempDir dir;
  const std::string out = dir.file("rep");
  ASSERT_EQ(run_cli("report --gnuplot /nonexistent/gnuplot --quiet --traces --out " + out).exit_code, 0);
  ASSERT_TRUE(fs::is_directory(out + "/traces"));
  ASSERT_EQ(run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out " + out).exit_code, 0);
  EXPECT_FALSE(fs::exists(out + "/traces")) << "the earlier report's traces are not this report's";
}

TEST(CliOutputSet, ReportKeepsItsOutsModeAndWritesAMarkdownInASubfolderOfIt) {
  TempDir dir;
  const std::string out = dir.file("rep");
  fs::create_directories(out + "/sub");
  fs::permissions(out, fs::perms::owner_all);
  const auto r =
      run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out " + out + " --markdown " + out + "/sub/report.md");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(read_text(out + "/sub/report.md").find("## Claims, paper against ours"), std::string::npos);
  EXPECT_EQ(fs::status(out).permissions(), fs::perms::owner_all) << "a private report stays private";
  const auto clash =
      run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out " + out + " --markdown " + out + "/claims.csv");
  EXPECT_EQ(clash.exit_code, 2) << clash.output;
  EXPECT_NE(clash.output.find("--markdown"), std::string::npos) << clash.output;
}

TEST(CliOutputSet, ALinkToNothingAsReportOutExitsTwoBeforeAnyFlight) {
  TempDir dir;
  fs::create_symlink(dir.file("nowhere"), dir.path() / "dangling");
  const auto r = run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out " + dir.file("dangling"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("symbolic link to nothing"), std::string::npos) << r.output;
  const auto slash = run_cli("report --gnuplot /nonexistent/gnuplot --quiet --out " + dir.file("new") + "/");
  EXPECT_EQ(slash.exit_code, 0) << slash.output;
  EXPECT_TRUE(fs::exists(dir.file("new") + "/claims.csv"));
}

TEST(CliOutputSet, CompareWithoutGnuplotLinksOnlyTheFilesItWrote) {
  TempDir dir;
  const std::string out = dir.file("cmp");
  const auto r =
      run_shell("PATH=/nonexistent " + std::string(LADRC_CLI_PATH) + " compare " + source_path("configs/quick.json") +
                " --stage yaw --optimizers pso --seeds 1 --budget 16 --quiet --out " + out + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& e : fs::directory_iterator(out)) {
    const bool dangles = fs::is_symlink(e.symlink_status()) && !fs::exists(e.path());
    EXPECT_FALSE(dangles) << e.path().filename();
  }
  EXPECT_FALSE(fs::exists(fs::symlink_status(out + "/convergence.png")));
}

}  // namespace
}  // namespace ladrc
