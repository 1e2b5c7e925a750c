// Output safety (issue 10, item 5; issue 17): what a job or the command line names and what
// reaches generated code, file names or a shell is validated; nothing that is not ours is
// replaced ("-" is stdout, special files are refused or written through); tune's outputs land
// as a set, whole after a kill at any moment or a full disk; one run per --out.
// (An interrupted run leaving the previous outputs intact: tests/cli_tune_test.cpp.)
// Device nodes, FIFOs and symlinks are made only inside each test's own temporary directory.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "test_support.hpp"

namespace ladrc {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace ladrc::testing;

// quick.json's yaw stage alone on a small budget, in `dir` with the scenarios beside it.
json small_job(const TempDir& dir) {
  fs::copy(source_path("configs/scenarios"), dir.path() / "scenarios", fs::copy_options::recursive);
  json job = json::parse(read_text(source_path("configs/quick.json")));
  json yaw = job["stages"][3];
  job["stages"] = json::array({yaw});
  job["optimizer"]["budget"] = 48;
  job["optimizer"]["swarm_size"] = 8;
  return job;
}

TEST(OutputSafety, HostileJobNameCannotBreakTheGeneratedHeaderOrTable) {
  TempDir dir;
  json job = small_job(dir);
  job["name"] = "evil */ int broken = \\\n#error injected\n\" '; rm -rf /";
  const std::string path = dir.write("job.json", job.dump(2));
  const auto r = run_cli("tune " + path + " --quiet --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string header = read_text(dir.file("out/gains.hpp"));
  EXPECT_EQ(header.find("\n#error"), std::string::npos) << header;  // the newline was replaced
  EXPECT_EQ(header.find("\\\n"), std::string::npos) << header;      // no line continuation
  const std::string check =
      "echo '#include \"gains.hpp\"' | c++ -std=c++17 -fsyntax-only -I" + dir.file("out") + " -x c++ -";
  EXPECT_EQ(std::system(check.c_str()), 0) << header;
  // In the table the name stays on its title line.
  const std::string table = read_text(dir.file("out/table.md"));
  EXPECT_EQ(table.find("\n#error"), std::string::npos) << table;
  EXPECT_EQ(json::parse(read_text(dir.file("out/gains.json")))["job"]["name"], job["name"]);
}

TEST(OutputSafety, AnInputInsideTheOutputSetIsRefusedBeforeAnyWork) {
  TempDir dir;
  json job = small_job(dir);
  const std::string first = dir.write("job.json", job.dump(2));
  ASSERT_EQ(run_cli("tune " + first + " --quiet --out " + dir.file("out")).exit_code, 0);
  const std::string before = read_text(dir.file("out/gains.json"));
  // The next job starts from the gains the first wrote, and would write its own over them.
  job["initial_gains"] = "out/gains.json";
  const auto r = run_cli("tune " + dir.write("next.json", job.dump(2)) + " --quiet --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is an input of this run"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir.file("out/gains.json")), before);
}

TEST(OutputSafety, CompareRefusesAnOutputThatIsNotOursBeforeAnyRunAndLeavesItAsItWas) {
  TempDir dir;
  fs::create_directories(dir.path() / "out");
  const std::string outside = dir.write("outside.md", "not compare's");
  fs::create_symlink(outside, dir.path() / "out" / "compare.md");
  const auto r = run_cli("compare " + source_path("configs/quick.json") +
                         " --stage yaw --optimizers pso --seeds 1 --budget 16 --quiet --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("compare.md"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir.path() / "out" / "compare.md"));
  EXPECT_EQ(read_text(outside), "not compare's");
  // Refused before the runs: nothing else was written.
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "compare.json"));
}

TEST(OutputSafety, StageNamesThatCouldBePathsAreRefused) {
  TempDir dir;
  json job = small_job(dir);
  for (const char* name : {"../escape", "a/b", "", "x y", "9lives"}) {
    job["stages"][0]["name"] = name;
    const auto r = run_cli("validate " + dir.write("job.json", job.dump(2)));
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_NE(r.output.find("/stages/0/name"), std::string::npos) << r.output;
  }
}

// gnuplot runs in --out with a script that names its files relative to it, started without
// a shell: a folder name that would end a quoted string and run a command is just a name.
TEST(OutputSafety, CompareOutFolderNamedLikeAnInjectionIsOnlyAName) {
  TempDir dir;
  const std::string job = dir.write("job.json", small_job(dir).dump(2));
  const std::string marker = dir.file("INJECTED");
  const std::string out = dir.file("x'; system 'touch " + marker + "'; '");
  const auto r = run_cli("compare " + job + " --quiet --seeds 1 --budget 16 --optimizers pso --out \"" + out + "\"");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out + "/compare.md"));
  const std::string script = read_text(out + "/convergence.gp");
  EXPECT_EQ(script.find(marker), std::string::npos) << script;
  EXPECT_FALSE(fs::exists(marker));
}

const std::vector<std::string> kSet = {"gains.json", "table.md",    "table.csv",
                                       "gains.hpp",  "history.csv", "metrics.json"};

// What --out holds besides the set's links: one generation and the run's own files.
std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    names.insert(n.rfind(".gen-", 0) == 0 ? ".gen-*" : n);
  }
  return names;
}

const std::set<std::string> kCommitted = {".current", ".gen-*",    ".lock",     "checkpoint.json", "gains.json",
                                          "table.md", "table.csv", "gains.hpp", "history.csv",     "metrics.json"};

TEST(OutputSafety, SuccessfulRunLeavesNoTemporaryFilesAndReplacesOutputsWhole) {
  TempDir dir;
  const std::string job = dir.write("job.json", small_job(dir).dump(2));
  const std::string out = dir.file("out");
  fs::create_directory(out);
  dir.write("out/gains.json", "previous\n");
  ASSERT_EQ(run_cli("tune " + job + " --quiet --out " + out).exit_code, 0);
  ASSERT_EQ(run_cli("tune " + job + " --quiet --out " + out).exit_code, 0);
  EXPECT_EQ(listing(out), kCommitted);
  const json gains = json::parse(read_text(out + "/gains.json"));
  EXPECT_TRUE(gains.contains("controllers"));
}

// Runs ladrc-tune in `dir` (so that a file named "-" would land there); stdout alone, or
// stdout and stderr together.
CommandResult run_in(const std::string& dir, const std::string& arguments, bool with_stderr = true) {
  const std::string command =
      "cd '" + dir + "' && " + std::string(LADRC_CLI_PATH) + " " + arguments + (with_stderr ? " 2>&1" : " 2>/dev/null");
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

const std::string kScenario = source_path("configs/scenarios/paper_attitude_steps.json");

TEST(OutputSafety, DashWritesEachSingleFileOutputToStdoutAloneAndCreatesNoFileNamedDash) {
  TempDir dir;
  const auto metrics = run_in(dir.path().string(), "simulate " + kScenario + " --metrics -", false);
  ASSERT_EQ(metrics.exit_code, 0);
  EXPECT_EQ(json::parse(metrics.output)["scenario"], "paper_attitude_steps");  // the file, no summary around it
  const auto trace = run_in(dir.path().string(), "simulate " + kScenario + " --trace -", false);
  ASSERT_EQ(trace.exit_code, 0);
  EXPECT_EQ(trace.output.rfind("# ", 0), 0u) << trace.output.substr(0, 80);
  EXPECT_EQ(trace_header(trace.output).rfind("t,", 0), 0u) << trace.output.substr(0, 80);
  const auto sweep = run_in(
      dir.path().string(),
      "simulate " + kScenario + " --fault-sweep --fault-time 5 --sweep-step 30 --sweep-max 30 --sweep-json -", false);
  ASSERT_EQ(sweep.exit_code, 0);
  EXPECT_TRUE(json::parse(sweep.output).is_object());
  const std::string job = dir.write("job.json", small_job(dir).dump(2));
  const auto log = run_in(dir.path().string(), "tune " + job + " --quiet --out out --log-jsonl -", false);
  ASSERT_EQ(log.exit_code, 0);
  EXPECT_EQ(json::parse(log.output.substr(0, log.output.find('\n')))["event"], "message");
  EXPECT_FALSE(fs::exists(dir.file("-")));
  EXPECT_EQ(run_cli("simulate " + kScenario + " --metrics - --trace -").exit_code, 2);
}

bool make_socket(const std::string& path) {
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (s < 0 || path.size() >= sizeof address.sun_path) return false;
  std::strcpy(address.sun_path, path.c_str());
  const bool bound = ::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  ::close(s);  // the socket file stays
  return bound;
}

TEST(OutputSafety, DirectorySymlinkAndSocketOutputsAreRefusedBeforeAnyWorkAndLeftAsTheyWere) {
  TempDir dir;
  fs::create_directory(dir.file("dir"));
  const std::string theirs = dir.write("theirs.csv", "theirs\n");
  fs::create_symlink(theirs, dir.file("link"));
  ASSERT_TRUE(make_socket(dir.file("sock")));
  const std::string job = dir.write("job.json", small_job(dir).dump(2));
  for (const char* name : {"dir", "link", "sock"}) {
    const std::string path = dir.file(name);
    const auto type = fs::symlink_status(path).type();
    for (const std::string flag : {"--metrics", "--trace"}) {
      const auto r = run_cli("simulate " + kScenario + " " + flag + " " + path);
      EXPECT_EQ(r.exit_code, 2) << flag << " " << name << "\n" << r.output;
      EXPECT_NE(r.output.find(flag + " " + path + ": exists and is a"), std::string::npos) << r.output;
    }
    const auto r = run_cli("tune " + job + " --quiet --out " + dir.file("out") + " --log-jsonl " + path);
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir.file("out"))) << "--out created before --log-jsonl was refused";
    EXPECT_EQ(fs::symlink_status(path).type(), type) << name;
  }
  EXPECT_EQ(read_text(theirs), "theirs\n");
}

TEST(OutputSafety, FifoAndCharacterDeviceOutputsAreWrittenThroughNeverRenamedOver) {
  TempDir dir;
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Nobody reading: exit 1 at once naming it, not a hang.
  const auto alone = run_cli("simulate " + kScenario + " --metrics " + fifo);
  EXPECT_EQ(alone.exit_code, 1) << alone.output;
  EXPECT_NE(alone.output.find(fifo + ": is a FIFO that no process is reading"), std::string::npos) << alone.output;
  std::string read_back;
  std::thread reader([&] { read_back = read_text(fifo); });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the reader has the FIFO open
  const auto through = run_cli("simulate " + kScenario + " --quiet --metrics " + fifo);
  reader.join();
  EXPECT_EQ(through.exit_code, 0) << through.output;
  EXPECT_EQ(json::parse(read_back)["scenario"], "paper_attitude_steps");
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));

  // Copies of /dev/null and /dev/full, made here (root only): the real nodes are never named.
  const std::string null_copy = dir.file("null"), full_copy = dir.file("full");
  if (::mknod(null_copy.c_str(), S_IFCHR | 0600, makedev(1, 3)) != 0 ||
      ::mknod(full_copy.c_str(), S_IFCHR | 0600, makedev(1, 7)) != 0)
    GTEST_SKIP() << "mknod is not permitted here";
  EXPECT_EQ(run_cli("simulate " + kScenario + " --quiet --trace " + null_copy).exit_code, 0);
  const auto full = run_cli("simulate " + kScenario + " --quiet --metrics " + full_copy);
  EXPECT_EQ(full.exit_code, 1) << full.output;
  EXPECT_NE(full.output.find(full_copy + ": write failed (No space left on device)"), std::string::npos) << full.output;
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(null_copy)));
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(full_copy)));
}

TEST(OutputSafety, LogJsonlRefusesTheRunsOwnInputsAndAMissingDirectoryBeforeCreatingOut) {
  TempDir dir;
  json job = small_job(dir);
  std::ofstream(dir.file("initial.json")) << read_text(source_path("configs/gains/hand_picked.json"));
  job["initial_gains"] = "initial.json";
  const std::string path = dir.write("job.json", job.dump(2));
  const std::string scenario = dir.file(job["stages"][0]["scenarios"][0].get<std::string>());
  for (const std::string& input : {path, scenario, dir.file("initial.json")}) {
    const std::string before = read_text(input);
    const auto r = run_cli("tune " + path + " --quiet --out " + dir.file("out") + " --log-jsonl " + input);
    EXPECT_EQ(r.exit_code, 2) << input << "\n" << r.output;
    EXPECT_NE(r.output.find("--log-jsonl " + input + ": is an input of this run"), std::string::npos) << r.output;
    EXPECT_EQ(read_text(input), before);
  }
  const auto r =
      run_cli("tune " + path + " --quiet --out " + dir.file("out") + " --log-jsonl " + dir.file("missing/dir/x"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("out")));
}

TEST(OutputSafety, TuneWithLogJsonlOnStdoutWritesOnlyJsonLinesThereAndTheTableToStderr) {
  TempDir dir;
  const std::string job = dir.write("job.json", small_job(dir).dump(2));
  const auto log = run_in(dir.path().string(), "tune " + job + " --out out --log-jsonl -", false);
  ASSERT_EQ(log.exit_code, 0) << log.output;
  std::istringstream lines(log.output);
  std::string line;
  int parsed = 0;
  while (std::getline(lines, line)) {
    EXPECT_TRUE(json::accept(line)) << "not a JSON line on stdout: " << line;
    ++parsed;
  }
  EXPECT_GT(parsed, 0);
  const auto both = run_in(dir.path().string(), "tune " + job + " --out out --log-jsonl -", true);
  EXPECT_NE(both.output.find("| cascade | loop |"), std::string::npos) << "the table went nowhere:\n" << both.output;
}

TEST(OutputSafety, LogJsonlToAFifoNobodyReadsExitsOneNamingIt) {
  TempDir dir;
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string job = dir.write("job.json", small_job(dir).dump(2));
  const auto r = run_cli("tune " + job + " --quiet --out " + dir.file("out") + " --log-jsonl " + fifo);
  EXPECT_EQ(r.exit_code, 1) << r.output;  // an output that cannot be written, as for --metrics
  EXPECT_NE(r.output.find(fifo + ": is a FIFO that no process is reading"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
}

// The six outputs' bytes (a missing file as ""), less the wall times that differ between two
// runs of one job: table.md's last line and history.csv's wall_seconds column.
std::map<std::string, std::string> set_bytes(const std::string& out) {
  std::map<std::string, std::string> bytes;
  for (const std::string& n : kSet) {
    std::istringstream in(fs::exists(out + "/" + n) ? read_text(out + "/" + n) : "");
    std::string line, kept;
    while (std::getline(in, line)) {
      if (n == "table.md" && line.find(" evaluations on ") != std::string::npos) continue;
      if (n == "history.csv") line = line.substr(0, line.rfind(','));
      kept += line + "\n";
    }
    bytes[n] = kept;
  }
  return bytes;
}

// The one of `sets` that `out` holds, by index, or -1 when its files are a mix or partial.
int which_set(const std::string& out, const std::vector<std::map<std::string, std::string>>& sets) {
  const auto now = set_bytes(out);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    if (now == sets[i]) return static_cast<int>(i);
  }
  return -1;
}

// Two jobs whose outputs differ in every file: quick.json's yaw stage with seeds 1 and 2.
struct TwoJobs {
  std::string previous, next;
  std::vector<std::map<std::string, std::string>> sets;  // previous, next
};

TwoJobs two_jobs(const TempDir& dir) {
  TwoJobs jobs;
  json job = small_job(dir);
  job["seed"] = 1;
  jobs.previous = dir.write("previous.json", job.dump(2));
  job["seed"] = 2;
  job["name"] = "next";
  jobs.next = dir.write("next.json", job.dump(2));
  for (const std::string& j : {jobs.previous, jobs.next}) {
    const std::string reference = dir.file("reference-" + fs::path(j).stem().string());
    EXPECT_EQ(run_cli("tune " + j + " --quiet --threads 2 --out " + reference).exit_code, 0);
    jobs.sets.push_back(set_bytes(reference));
  }
  return jobs;
}

TEST(OutputSafety, FullDiskExitsOneNamingTheFileAndLeavesThePreviousSetWhole) {
  TempDir dir;
  const TwoJobs jobs = two_jobs(dir);
  const std::string out = dir.file("out");
  ASSERT_EQ(run_cli("tune " + jobs.previous + " --quiet --threads 2 --out " + out).exit_code, 0);
  // A 20 kB file-size limit stands in for a full disk: the checkpoint (8 kB) fits, metrics.json
  // (39 kB) does not. (scripts/mutation_check.py also fills a real 64 kB tmpfs.)
  const std::string limited = "bash -c 'trap \"\" XFSZ; ulimit -f 20; exec " + std::string(LADRC_CLI_PATH) + " tune " +
                              jobs.next + " --quiet --threads 2 --out " + out + "' 2>&1";
  FILE* pipe = popen(limited.c_str(), "r");
  std::string output;
  char buffer[1024];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_NE(output.find(out + "/metrics.json: write failed (File too large)"), std::string::npos) << output;
  EXPECT_EQ(which_set(out, jobs.sets), 0);
  EXPECT_FALSE(json::parse(read_text(out + "/checkpoint.json"))["complete"].get<bool>());
  EXPECT_EQ(listing(out), kCommitted);  // the failed generation is gone
  // With room again, a resume writes the new set.
  ASSERT_EQ(run_cli("tune --resume " + out + " --quiet --threads 2").exit_code, 0);
  EXPECT_EQ(which_set(out, jobs.sets), 1);
}

// Starts `tune job --out out` with `prefix` (a tracer, or nothing) in front; returns its pid.
pid_t start_tune(const std::vector<std::string>& prefix, const std::string& job, const std::string& out) {
  return start_cli(prefix, {"tune", job, "--quiet", "--threads", "2", "--out", out}, out + ".log");
}

TEST(OutputSafety, KillNineAtAnyMomentLeavesTheWholePreviousOrTheWholeNewSet) {
  TempDir dir;
  const TwoJobs jobs = two_jobs(dir);
  const bool have_strace = std::system("strace -V > /dev/null 2>&1") == 0;
  // With strace: SIGKILL on entry to the n-th call of one step of the writing — the
  // checkpoint's and the commit's renames, the links, the generation's directory, a sync
  // after the commit — the moments a random kill rarely hits. Then kills at random times.
  std::vector<std::pair<std::string, int>> kills;
  if (have_strace) kills = {{"renameat", 1}, {"renameat", 2}, {"renameat", 3}, {"mkdirat", 1}, {"symlinkat", 1}};
  kills.push_back({"", 150});
  kills.push_back({"", 400});
  std::mt19937 random(17);
  std::set<int> held_sets;
  for (std::size_t k = 0; k < kills.size(); ++k) {
    const auto& [call, n] = kills[k];
    const std::string out = dir.file("out" + std::to_string(k));
    ASSERT_EQ(run_cli("tune " + jobs.previous + " --quiet --threads 2 --out " + out).exit_code, 0);
    int status = 0;
    if (!call.empty()) {
      const pid_t pid = start_tune({"strace", "-f", "-qq", "-o", out + ".strace", "-e", "trace=" + call, "-e",
                                    "inject=" + call + ":signal=SIGKILL:when=" + std::to_string(n)},
                                   jobs.next, out);
      waitpid(pid, &status, 0);
    } else {
      const pid_t pid = start_tune({}, jobs.next, out);
      std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(n / 2, n)(random)));
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
    }
    const std::string at = call.empty() ? "a random kill" : call + " call " + std::to_string(n);
    const int held = which_set(out, jobs.sets);
    EXPECT_NE(held, -1) << "a mix after " << at;
    held_sets.insert(held);
    // The checkpoint says complete only beside the set it produced (the previous run's, until
    // the killed one saved its first).
    const json checkpoint = json::parse(read_text(out + "/checkpoint.json"));
    if (checkpoint["complete"].get<bool>() && held != -1) {
      EXPECT_EQ(checkpoint["job_text"].get<std::string>(), read_text(held == 1 ? jobs.next : jobs.previous)) << at;
    }
    // The next run removes what the killed one left and commits the new set.
    ASSERT_EQ(run_cli("tune " + jobs.next + " --quiet --threads 2 --out " + out).exit_code, 0);
    EXPECT_EQ(which_set(out, jobs.sets), 1);
    EXPECT_EQ(listing(out), kCommitted) << at;
  }
  // Killed before and after the commit: both outcomes were seen.
  if (have_strace) {
    EXPECT_EQ(held_sets, (std::set<int>{0, 1}));
  }
}

TEST(OutputSafety, SecondRunOnTheSameOutExitsTwoNamingTheFirstRunsPid) {
  TempDir dir;
  json job = small_job(dir);
  job["optimizer"]["budget"] = 4000;  // long enough to be caught running
  job["optimizer"]["iterations"] = 400;
  const std::string path = dir.write("job.json", job.dump(2));
  const std::string out = dir.file("out");
  const pid_t first = start_tune({}, path, out);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!(fs::exists(out + "/.lock") && !read_text(out + "/.lock").empty()) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto second = run_cli("tune " + path + " --quiet --out " + out);
  kill(first, SIGINT);
  int status = 0;
  waitpid(first, &status, 0);
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find("--out " + out + ": another ladrc-tune run (pid " + std::to_string(first) + ")"),
            std::string::npos)
      << second.output;
}

TEST(OutputSafety, OccupiedOutputNameIsRefusedBeforeAnyWorkAndOutDotWorks) {
  TempDir dir;
  const std::string job = dir.write("job.json", small_job(dir).dump(2));
  fs::create_directories(dir.file("out/table.md"));
  const auto r = run_cli("tune " + job + " --quiet --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(dir.file("out/table.md") + ": exists and is a directory"), std::string::npos) << r.output;
  EXPECT_EQ(listing(dir.file("out")), std::set<std::string>{"table.md"});
  fs::create_directory(dir.file("here"));
  ASSERT_EQ(run_in(dir.file("here"), "tune " + job + " --quiet --out .").exit_code, 0);
  ASSERT_EQ(run_in(dir.file("here"), "tune " + job + " --quiet --out .").exit_code, 0);
  EXPECT_EQ(listing(dir.file("here")), kCommitted);
  EXPECT_TRUE(json::parse(read_text(dir.file("here/gains.json"))).contains("controllers"));
}

}  // namespace
}  // namespace ladrc
