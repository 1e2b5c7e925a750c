// `ladrc-tune tune` and `validate` as a user runs them: outputs, determinism across thread
// counts, interruption and resume (SIGINT and kill -9), and broken jobs refused before any
// output is written.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "test_support.hpp"

namespace {

using namespace ladrc::testing;
using Json = nlohmann::json;

// The job these tests tune: configs/quick.json. Under the sanitizers (LADRC_TESTS_SANITIZED, set
// by cmake/LadrcSanitizers.cmake) one full quick.json tune took 47 s against 12 s in the normal
// build (docs/hardening.md), and this file tunes it eight times; there the tests of outputs,
// determinism and interruption tune quick.json on a smaller swarm and budget instead: the same
// stages, scenarios, outputs and code paths, at most 120 evaluations per stage instead of 1500.
// TunedGainsBeatHandPickedOnEveryScenarioTheyWereTunedOn keeps the full budget in every build:
// its assertion is about what that budget achieves.
std::string quick_job() {
#ifdef LADRC_TESTS_SANITIZED
  static const TempDir dir;
  static const std::string path = [] {
    Json job = Json::parse(read_text(source_path("configs/quick.json")));
    job["optimizer"]["swarm_size"] = 6;
    job["optimizer"]["iterations"] = 3;
    job["optimizer"]["budget"] = 120;
    // The copy lives outside configs/: its scenarios are named by absolute path.
    for (Json& stage : job["stages"]) {
      for (Json& scenario : stage["scenarios"]) scenario = source_path("configs/" + scenario.get<std::string>());
    }
    return dir.write("quick-sanitized.json", job.dump(2));
  }();
  return path;
#else
  return source_path("configs/quick.json");
#endif
}

// configs/quick.json, to be mutated and written back with write_job.
Json paper_job() { return Json::parse(read_text(source_path("configs/quick.json"))); }

std::string write_job(const TempDir& dir, const Json& job) {
  return ladrc::testing::write_job_beside_shipped_scenarios(dir, job.dump(2));
}

TEST(CliTune, QuickJobWritesEveryOutput) {
  TempDir dir;
  const auto r = run_cli("tune " + quick_job() + " --out " + dir.file("out") + " --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| altitude | z | 1 |"), std::string::npos) << r.output;
  for (const char* f : {"gains.json", "table.md", "table.csv", "gains.hpp", "history.csv", "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir.file("out/") + f)) << f;
  }
  const Json gains = Json::parse(read_text(dir.file("out/gains.json")));
  EXPECT_EQ(gains["format"], "ladrc-gains");
  EXPECT_EQ(gains["version"], 1);
  for (const char* loop : {"x", "y", "z", "vx", "vy", "vz", "theta", "phi", "psi"}) {
    ASSERT_TRUE(gains["controllers"].contains(loop)) << loop;
    EXPECT_GT(gains["controllers"][loop]["wc"].get<double>(), 0.0);
  }
  for (const char* key : {"tool_version", "seed", "threads", "evaluations"})
    EXPECT_TRUE(gains["provenance"].contains(key)) << key;
  const std::string table = read_text(dir.file("out/table.csv"));
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 10);  // header + nine controllers
  const std::string history = read_text(dir.file("out/history.csv"));
  EXPECT_EQ(history.rfind("stage,iteration,evaluations,best,mean,wall_seconds\n", 0), 0u);
}

TEST(CliTune, SameSeedGivesBitIdenticalGainsOnOneAndTwoThreads) {
  TempDir dir;
  ASSERT_EQ(run_cli("tune " + quick_job() + " --quiet --threads 1 --out " + dir.file("one")).exit_code, 0);
  ASSERT_EQ(run_cli("tune " + quick_job() + " --quiet --threads 2 --out " + dir.file("two")).exit_code, 0);
  EXPECT_EQ(read_text(dir.file("one/gains.hpp")), read_text(dir.file("two/gains.hpp")));
  EXPECT_EQ(read_text(dir.file("one/table.csv")), read_text(dir.file("two/table.csv")));
}

TEST(CliTune, TunedGainsBeatHandPickedOnEveryScenarioTheyWereTunedOn) {
  TempDir dir;
  // quick.json itself, also under the sanitizers: a smaller budget does not improve every stage.
  const std::string job = source_path("configs/quick.json");
  ASSERT_EQ(run_cli("tune " + job + " --quiet --out " + dir.file("out")).exit_code, 0);
  const Json metrics = Json::parse(read_text(dir.file("out/metrics.json")));
  ASSERT_EQ(metrics["stages"].size(), 4u);
  for (const Json& stage : metrics["stages"]) {
    // Each stage improves on what it was handed, and the final gains beat the job's
    // initial, hand-picked gains on every stage's cost and on every scenario of every
    // stage, although later stages retune loops that earlier stages' flights use.
    // A stage handed gains that already regress one of its flights may trade its own cost for
    // removing that regression (the guard, docs/jobs.md): quick.json's x stage does, 7.92 ->
    // 8.12, handed an attitude-step flight 0.2 % worse than the hand-picked gains fly it.
    bool handed_a_regression = false;
    for (const Json& s : stage["scenarios"])
      handed_a_regression |= s["stage_entry"]["cost"].get<double>() > s["job_initial"]["cost"].get<double>();
    if (!handed_a_regression) {
      EXPECT_LT(stage["cost_after"].get<double>(), stage["cost_before"].get<double>()) << stage["stage"];
    }
    // A stage whose own cost rose says why in table.md, on each of its rows.
    if (stage["cost_after"].get<double>() > stage["cost_before"].get<double>()) {
      const std::string row = "| " + stage["stage"].get<std::string>() + " | ";
      const std::string table = read_text(dir.file("out/table.md"));
      const std::size_t at = table.find(row);
      ASSERT_NE(at, std::string::npos) << table;
      EXPECT_NE(table.substr(at, table.find('\n', at) - at).find("accepted to undo a regression"), std::string::npos)
          << table;
    }
    EXPECT_LT(stage["cost_final"].get<double>(), stage["cost_job_initial"].get<double>()) << stage["stage"];
    for (const Json& s : stage["scenarios"]) {
      EXPECT_FALSE(s["final"]["diverged"].get<bool>()) << stage["stage"] << " / " << s["scenario"];
      // The smoothness and attitude figures travel with every scenario's metrics.
      for (const char* key : {"rotor_rate_rms", "max_rotor_step", "max_abs_phi", "max_abs_theta", "tilt_excess"})
        EXPECT_TRUE(s["final"][key].is_number()) << key << " of " << stage["stage"] << " / " << s["scenario"];
      EXPECT_LT(s["final"]["cost"].get<double>(), s["job_initial"]["cost"].get<double>())
          << stage["stage"] << " / " << s["scenario"];
    }
  }
}

TEST(CliTune, ValidateNamesABadRegressionGuardWeight) {
  TempDir dir;
  for (const char* bad : {"-1", "\"heavy\"", "1e12"}) {
    Json job = Json::parse(read_text(quick_job()));
    job["no_regression"] = Json::parse(std::string("{\"weight\": ") + bad + ", \"wieght\": 1}");
    dir.write("job.json", job.dump());
    const auto r = run_cli("validate " + dir.file("job.json"));
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.output.find("/no_regression/weight"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("/no_regression/wieght"), std::string::npos) << r.output;
  }
}

TEST(CliTune, CopiedJobWithShippedScenarioPathsIsToldPathsAreRelativeToTheJob) {
  TempDir dir;
  // configs/quick.json itself (quick_job() names its scenarios by absolute path under the
  // sanitizers): it names "scenarios/paper_...json", absent beside the copy.
  dir.write("job.json", read_text(source_path("configs/quick.json")));
  const auto r = run_cli("validate " + dir.file("job.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("relative to the job file"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("did you mean \"scenarios/paper_hover_noise.json\""), std::string::npos) << r.output;
}

TEST(CliTune, StageOptionRunsOneStageAlone) {
  TempDir dir;
  const auto r = run_cli("tune " + quick_job() + " --stage yaw --quiet --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json gains = Json::parse(read_text(dir.file("out/gains.json")));
  EXPECT_EQ(gains["controllers"].size(), 1u);
  EXPECT_TRUE(gains["controllers"].contains("psi"));
  EXPECT_EQ(gains["fixed"].size(), 8u);
  const auto bad = run_cli("tune " + quick_job() + " --stage yawn --quiet --out " + dir.file("bad"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("yawn"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad")));
}

TEST(CliTune, GainPushedAgainstItsBoxIsWarnedAboutAndListedAtBound) {
  TempDir dir;
  Json job = paper_job();
  // Alone, the yaw stage tunes psi wc to 5-10 rad/s; a box starting at 12 holds it on the
  // lower wall (measured: 12.02, 0.0 % of the box in its log scale). The box is wide so
  // that 1 % of it is a clear margin (a factor 1.047) for a swarm that never lands exactly.
  for (Json& stage : job["stages"]) {
    if (stage["name"] == "yaw") stage["bounds"] = {{"psi", {{"wc", {12.0, 1200.0}}}}};
  }
  const auto r = run_cli("tune " + write_job(dir, job) + " --stage yaw --quiet --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: stage yaw: psi wc = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(lower wall)"), std::string::npos) << r.output;
  const Json metrics = Json::parse(read_text(dir.file("out/metrics.json")));
  ASSERT_EQ(metrics["at_bound"].size(), 1u) << metrics["at_bound"].dump();
  EXPECT_EQ(metrics["at_bound"][0]["loop"], "psi");
  EXPECT_EQ(metrics["at_bound"][0]["gain"], "wc");
  EXPECT_NE(read_text(dir.file("out/table.md")).find("† On a wall"), std::string::npos);
}

TEST(CliTune, GeneratedHeaderCompilesAndHoldsTheTunedGains) {
  TempDir dir;
  ASSERT_EQ(run_cli("tune " + quick_job() + " --stage yaw --quiet --out " + dir.file("out")).exit_code, 0);
  dir.write("main.cpp",
            "#include \"gains.hpp\"\n#include <cstdio>\nint main() { static_assert(tuned_gains::psi.order == 2);\n"
            "std::printf(\"%.17g\\n\", tuned_gains::kAllLoops[8].wc); }\n");
  const std::string compile =
      "c++ -std=c++17 -I" + dir.file("out") + " " + dir.file("main.cpp") + " -o " + dir.file("app");
  ASSERT_EQ(std::system(compile.c_str()), 0);
  FILE* pipe = popen(dir.file("app").c_str(), "r");
  char buffer[64] = {};
  ASSERT_NE(std::fgets(buffer, sizeof buffer, pipe), nullptr);
  pclose(pipe);
  const Json gains = Json::parse(read_text(dir.file("out/gains.json")));
  EXPECT_EQ(std::stod(buffer), gains["controllers"]["psi"]["wc"].get<double>());
}

// Starts `tune` in the background and stops it with `signal` once its first checkpoint
// exists. Returns the exit status.
int interrupt_tune(const std::string& out_dir, int signal_number) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(LADRC_CLI_PATH, LADRC_CLI_PATH, "tune", quick_job().c_str(), "--quiet", "--threads", "1", "--out",
          out_dir.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(out_dir + "/checkpoint.json") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, signal_number);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

TEST(CliTune, SigintWritesACheckpointExits130AndResumesToTheSameGains) {
  TempDir dir;
  ASSERT_EQ(run_cli("tune " + quick_job() + " --quiet --threads 2 --out " + dir.file("full")).exit_code, 0);
  const int status = interrupt_tune(dir.file("cut"), SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(Json::parse(read_text(dir.file("cut/checkpoint.json")))["complete"].get<bool>());
  EXPECT_FALSE(std::filesystem::exists(dir.file("cut/gains.json")));
  const auto resumed = run_cli("tune --resume " + dir.file("cut") + " --quiet --threads 2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_text(dir.file("full/gains.hpp")), read_text(dir.file("cut/gains.hpp")));
  EXPECT_EQ(read_text(dir.file("full/table.csv")), read_text(dir.file("cut/table.csv")));
}

TEST(CliTune, ResumeAfterKillNineEndsWithTheSameGains) {
  TempDir dir;
  ASSERT_EQ(run_cli("tune " + quick_job() + " --quiet --out " + dir.file("full")).exit_code, 0);
  const int status = interrupt_tune(dir.file("cut"), SIGKILL);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto resumed = run_cli("tune --resume " + dir.file("cut") + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_text(dir.file("full/gains.hpp")), read_text(dir.file("cut/gains.hpp")));
}

TEST(CliTune, ResumeAfterKillNineLeavesOneGenerationAndNoTemporaryFiles) {
  TempDir dir;
  const int status = interrupt_tune(dir.file("cut"), SIGKILL);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  ASSERT_EQ(run_cli("tune --resume " + dir.file("cut") + " --quiet").exit_code, 0);
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("cut"))) {
    const std::string n = e.path().filename().string();
    names.insert(n.rfind(".gen-", 0) == 0 ? ".gen-*" : n);
  }
  EXPECT_EQ(names, (std::set<std::string>{".current", ".gen-*", ".lock", "checkpoint.json", "gains.json", "table.md",
                                          "table.csv", "gains.hpp", "history.csv", "metrics.json"}));
  EXPECT_TRUE(Json::parse(read_text(dir.file("cut/checkpoint.json")))["complete"].get<bool>());
}

TEST(CliTune, InterruptedRunLeavesThePreviousOutputsIntact) {
  TempDir dir;
  ASSERT_EQ(run_cli("tune " + quick_job() + " --quiet --stage yaw --out " + dir.file("out")).exit_code, 0);
  const std::string before = read_text(dir.file("out/gains.json"));
  std::filesystem::remove(dir.file("out/checkpoint.json"));
  const int status = interrupt_tune(dir.file("out"), SIGINT);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  EXPECT_EQ(read_text(dir.file("out/gains.json")), before);
}

TEST(CliTune, ResumeOfAMissingOrForeignCheckpointExitsTwo) {
  TempDir dir;
  EXPECT_EQ(run_cli("tune --resume " + dir.file("nothing")).exit_code, 2);
  std::filesystem::create_directories(dir.file("foreign"));
  dir.write("foreign/checkpoint.json", R"({"format": "something-else"})");
  const auto r = run_cli("tune --resume " + dir.file("foreign"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("checkpoint"), std::string::npos) << r.output;
}

TEST(CliTune, VariantsExpandIntoAnEnsembleAndLogJsonlRecordsProgress) {
  TempDir dir;
  Json job = paper_job();
  Json yaw = job["stages"][3];
  yaw["scenarios"] = Json::array({{{"file", "scenarios/paper_mass_plus30.json"},
                                   {"variants", {{"mass_scale", {1.0, 1.3}}, {"inertia_scale", {0.7, 1.0}}}}}});
  yaw["ensemble"] = {{"aggregate", "worst"}};
  yaw["optimizer"] = {{"budget", 300}};
  job["stages"] = Json::array({yaw});
  const std::string path = write_job(dir, job);
  const auto v = run_cli("validate " + path);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("4 stage scenario(s)"), std::string::npos) << v.output;
  const auto r =
      run_cli("tune " + path + " --quiet --out " + dir.file("out") + " --log-jsonl " + dir.file("log.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json metrics = Json::parse(read_text(dir.file("out/metrics.json")));
  EXPECT_EQ(metrics["stages"][0]["scenarios"].size(), 4u);
  std::istringstream log(read_text(dir.file("log.jsonl")));
  std::string line;
  int batches = 0, ends = 0;
  std::size_t last_evaluations = 0, last_iteration = 0;
  while (std::getline(log, line)) {
    const Json event = Json::parse(line);
    if (event["event"] == "batch") {
      ++batches;
      last_evaluations = event["evaluations"].get<std::size_t>();
      // The optimiser's iteration count rides along, never going back.
      EXPECT_GE(event["iteration"].get<std::size_t>(), last_iteration);
      last_iteration = event["iteration"].get<std::size_t>();
    }
    if (event["event"] == "stage_end") ++ends;
  }
  EXPECT_GT(batches, 3);
  EXPECT_GT(last_iteration, 0u);
  EXPECT_EQ(ends, 1);
  EXPECT_LE(last_evaluations, 300u);
}

}  // namespace

namespace {

TEST(CliTune, JobLevelFaultProcessorSwitchReachesEveryStageScenario) {
  TempDir dir;
  Json job = paper_job();
  Json altitude = job["stages"][0];
  altitude["scenarios"] = Json::array({"scenarios/paper_rotor_fault.json"});
  altitude["optimizer"] = {{"budget", 40}, {"swarm_size", 8}};
  job["stages"] = Json::array({altitude});
  job["fault_processor"] = {{"enabled", false}};
  ASSERT_EQ(run_cli("tune " + write_job(dir, job) + " --quiet --out " + dir.file("off")).exit_code, 0);
  job["fault_processor"] = {{"enabled", true}, {"filter_tau", 0.1}};
  ASSERT_EQ(run_cli("tune " + write_job(dir, job) + " --quiet --out " + dir.file("on")).exit_code, 0);
  const Json off = Json::parse(read_text(dir.file("off/metrics.json")));
  const Json on = Json::parse(read_text(dir.file("on/metrics.json")));
  // The same hand-picked gains fly differently once the processor cancels the rotor loss.
  EXPECT_NE(off["stages"][0]["cost_job_initial"], on["stages"][0]["cost_job_initial"]);
  job["fault_processor"] = {{"enabled", "yes"}};
  const auto bad = run_cli("validate " + write_job(dir, job));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("/fault_processor/enabled"), std::string::npos) << bad.output;
}

}  // namespace
