// `mpirun -np K ladrc-tune tune` as a cluster user checks it before trusting it: the same
// outputs byte for byte as one process, for K = 2 and 3; a worker killed or hung mid-run
// ends the job with a message and a checkpoint that resumes, on fewer ranks or none, to the
// same gains. Compiled only when Open MPI was found (tests/CMakeLists.txt). The machine has
// fewer cores than ranks, hence --oversubscribe and one thread per rank.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "distributed/packet.hpp"
#include "test_support.hpp"

namespace {

using namespace ladrc::testing;
using Json = nlohmann::json;

std::string quick_job() { return source_path("configs/quick.json"); }

std::string mpirun(int ranks) {
  return std::string(LADRC_MPIEXEC) + " --allow-run-as-root --oversubscribe -x OMP_NUM_THREADS=1 -np " +
         std::to_string(ranks) + " " + LADRC_CLI_PATH;
}

// The single-process run every distributed one is compared with.
std::string reference_run(const TempDir& dir) {
  const std::string out = dir.file("single");
  const auto r = run_cli("tune " + quick_job() + " --quiet --threads 1 --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

void expect_same_outputs(const std::string& a, const std::string& b) {
  // checkpoint.json holds the cost of every batch as IEEE bits: equal files mean every
  // rollout of the run came out the same.
  for (const char* f : {"gains.json", "gains.hpp", "table.csv", "metrics.json", "checkpoint.json"}) {
    const std::string left = read_text(a + "/" + f), right = read_text(b + "/" + f);
    EXPECT_FALSE(left.empty()) << f;
    EXPECT_TRUE(left == right) << f << " differs between " << a << " and " << b;
  }
}

TEST(MpiTune, TwoRanksWriteTheSingleProcessOutputsByteForByte) {
  TempDir dir;
  const std::string single = reference_run(dir);
  const auto r = run_shell(mpirun(2) + " tune " + quick_job() + " --threads 1 --out " + dir.file("two"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("on 2 MPI ranks with 2 threads in all on 1 host(s)"), std::string::npos) << r.output;
  // Only rank 0 prints the table.
  EXPECT_EQ(r.output.find("| altitude | z |"), r.output.rfind("| altitude | z |")) << r.output;
  expect_same_outputs(single, dir.file("two"));
}

TEST(MpiTune, ThreeRanksWriteTheSingleProcessOutputsByteForByte) {
  TempDir dir;
  const std::string single = reference_run(dir);
  const auto r = run_shell(mpirun(3) + " tune " + quick_job() + " --quiet --threads 1 --out " + dir.file("three"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_outputs(single, dir.file("three"));
}

TEST(MpiTune, BadJobEndsEveryRankWithExitTwo) {
  TempDir dir;
  const auto r = run_shell(mpirun(2) + " tune " + dir.file("missing.json") + " --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("missing.json"), std::string::npos) << r.output;
}

TEST(MpiTune, OtherCommandsRefuseToRunAsSeveralRanks) {
  TempDir dir;
  const auto r = run_shell(mpirun(2) + " simulate " + source_path("configs/scenarios/paper_hover_noise.json") +
                           " --quiet --metrics " + dir.file("m.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("only `tune` runs on several ranks"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.json")));
}

// mpirun's children that run ladrc-tune, by MPI rank.
std::optional<pid_t> rank_pid(pid_t launcher, int rank) {
  namespace fs = std::filesystem;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string pid, comm, state;
    long parent = 0;
    if (!(stat >> pid >> comm >> state >> parent) || parent != launcher) continue;
    const std::string env = read_text((entry.path() / "environ").string());
    if (env.find(std::string("OMPI_COMM_WORLD_RANK=") + std::to_string(rank) + '\0') != std::string::npos)
      return static_cast<pid_t>(std::stol(name));
  }
  return std::nullopt;
}

struct Launched {
  pid_t pid;
  std::string log;  // stdout and stderr of mpirun
};

// Starts `mpirun -np ranks tune quick.json ...` in the background with a progress log.
Launched launch(const TempDir& dir, int ranks, const std::string& out, const std::string& extra) {
  const std::string log = dir.file("mpirun.log");
  const std::string command = "exec " + mpirun(ranks) + " tune " + quick_job() + " --quiet --threads 1 --out " + out +
                              " --log-jsonl " + dir.file("progress.jsonl") + " " + extra + " > " + log + " 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return {pid, log};
}

// Waits until rank 0 has started the job's second stage, so that the signal lands mid-run.
bool wait_for_second_stage(const TempDir& dir) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (read_text(dir.file("progress.jsonl")).find("\"stage\":\"x\"") != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(MpiTune, KilledWorkerLeavesACheckpointThatResumesWithoutMpiToTheSameGains) {
  TempDir dir;
  const std::string single = reference_run(dir);
  const std::string cut = dir.file("cut");
  const Launched run = launch(dir, 3, cut, "");
  ASSERT_TRUE(wait_for_second_stage(dir)) << read_text(run.log);
  const std::optional<pid_t> worker = rank_pid(run.pid, 1);
  ASSERT_TRUE(worker) << "no rank 1 among mpirun's children";
  kill(*worker, SIGKILL);
  const int code = wait_exit(run.pid);
  const std::string log = read_text(run.log);
  if (code == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  // mpirun names the rank that died, then stops the others with SIGTERM; rank 0 says so and
  // writes its checkpoint in the second mpirun gives it.
  EXPECT_NE(log.find("rank 1"), std::string::npos) << log;
  EXPECT_NE(log.find("writing the checkpoint"), std::string::npos) << log;
  EXPECT_NE(log.find("resume with: ladrc-tune tune --resume " + cut), std::string::npos) << log;
  EXPECT_FALSE(Json::parse(read_text(cut + "/checkpoint.json"))["complete"].get<bool>());
  EXPECT_FALSE(std::filesystem::exists(cut + "/gains.json"));
  const auto resumed = run_cli("tune --resume " + cut + " --quiet --threads 1");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_text(single + "/gains.json"), read_text(cut + "/gains.json"));
  EXPECT_EQ(read_text(single + "/checkpoint.json"), read_text(cut + "/checkpoint.json"));
}

TEST(MpiTune, HungWorkerIsLostAfterTheRankTimeoutAndTheRunResumesOnFewerRanks) {
  TempDir dir;
  const std::string single = reference_run(dir);
  const std::string cut = dir.file("cut");
  const Launched run = launch(dir, 3, cut, "--rank-timeout 2");
  ASSERT_TRUE(wait_for_second_stage(dir)) << read_text(run.log);
  const std::optional<pid_t> worker = rank_pid(run.pid, 2);
  ASSERT_TRUE(worker) << "no rank 2 among mpirun's children";
  kill(*worker, SIGSTOP);  // alive but silent: only rank 0's timeout can tell
  const int code = wait_exit(run.pid);
  const std::string log = read_text(run.log);
  if (code == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  EXPECT_EQ(code, 1) << log;
  // Silent while holding rollouts, or while rank 0 sends it the next command.
  EXPECT_NE(log.find("rank 2 did not"), std::string::npos) << log;
  EXPECT_NE(log.find("within 2 s (the process died, hangs, or its host is unreachable)"), std::string::npos) << log;
  EXPECT_NE(log.find("checkpoint written"), std::string::npos) << log;
  const auto resumed = run_shell(mpirun(2) + " tune --resume " + cut + " --quiet --threads 1");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_text(single + "/gains.json"), read_text(cut + "/gains.json"));
}

}  // namespace
