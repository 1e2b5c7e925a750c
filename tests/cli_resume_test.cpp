// `tune --resume DIR` cannot be fooled (issue 17, point 5): it replays logged costs without
// flying them, so a checkpoint whose inputs changed since, or whose content was edited, must
// be refused (exit 2, the file named) rather than mixed into gains that neither the original
// nor a fresh run would give. Each test runs a tiny job to completion (a complete checkpoint
// resumes like an interrupted one: every batch is replayed), then changes one thing.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "config/input_file.hpp"
#include "output/directory_lock.hpp"
#include "test_support.hpp"

namespace ladrc {
namespace {

using nlohmann::json;
using namespace ladrc::testing;

// configs/ copied into `dir` with configs/tiny.json: quick.json on a few dozen evaluations
// per stage, validation off, starting from a gains file and on an airframe file (Table 1's
// mass, so the flights are the paper's) so that they are inputs too.
std::string write_tiny_job(const TempDir& dir) {
  std::filesystem::copy(source_path("configs"), dir.file("configs"), std::filesystem::copy_options::recursive);
  dir.write("configs/tiny_airframe.json", R"({"name": "table 1", "mass": 1.731})");
  json job = json::parse(read_text(dir.file("configs/quick.json")));
  job["optimizer"]["swarm_size"] = 6;
  job["optimizer"]["iterations"] = 2;
  job["optimizer"]["budget"] = 40;
  job["validation"] = {{"noise_seeds", 0}};
  job["initial_gains"] = "gains/hand_picked.json";
  job["plant"] = "tiny_airframe.json";
  return dir.write("configs/tiny.json", job.dump(2));
}

void append(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::app) << text; }

class CliResume : public ::testing::Test {
 protected:
  void SetUp() override {
    job = write_tiny_job(dir);
    out = dir.file("out");
    const CommandResult r = run_cli("tune " + job + " --quiet --threads 2 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    checkpoint = out + "/checkpoint.json";
    pristine = read_text(checkpoint);
  }

  CommandResult resume(const std::string& extra = "") const {
    return run_cli("tune --resume " + out + " --quiet --threads 2" + extra);
  }

  TempDir dir;
  std::string job, out, checkpoint, pristine;
};

TEST_F(CliResume, ResumeAfterAnyInputChangedExitsTwoNamingTheFile) {
  ASSERT_EQ(resume().exit_code, 0) << "an untouched checkpoint must resume";
  const json stages = json::parse(read_text(job))["stages"];
  const std::string first = dir.file("configs/" + stages[0]["scenarios"][0].get<std::string>());
  const std::string later = dir.file("configs/" + stages[3]["scenarios"].back().get<std::string>());
  for (const std::string& input :
       {job, first, later, dir.file("configs/gains/hand_picked.json"), dir.file("configs/tiny_airframe.json")}) {
    const std::string before = read_text(input);
    append(input, " ");  // one byte: the run would not fly what it flew
    const CommandResult r = resume();
    EXPECT_EQ(r.exit_code, 2) << input << "\n" << r.output;
    EXPECT_NE(r.output.find(std::filesystem::path(input).filename().string() + ": changed"), std::string::npos)
        << r.output;
    std::ofstream(input, std::ios::trunc) << before;
  }
  std::filesystem::remove(first);
  const CommandResult gone = resume();
  EXPECT_EQ(gone.exit_code, 2) << gone.output;
  EXPECT_NE(gone.output.find("is gone"), std::string::npos) << gone.output;
}

TEST_F(CliResume, TamperedCheckpointExitsTwo) {
  const json original = json::parse(pristine);
  std::vector<std::pair<std::string, json>> tampered;
  json flipped = original;
  json& bits = flipped["stage_batches"][0][0]["cost_bits"][0];
  bits = bits.get<std::uint64_t>() ^ 1u;  // the last bit of one logged cost
  tampered.emplace_back("a bit of a logged cost", flipped);
  json tiny = original;
  tiny["stage_batches"][0][0]["cost_bits"][0] = 1e-300;
  tampered.emplace_back("a cost of 1e-300", tiny);
  json minus_inf = original;
  minus_inf["stage_batches"][0][0]["cost_bits"][0] = 0xfff0000000000000ULL;  // -inf's bits
  tampered.emplace_back("a cost of -inf", minus_inf);
  json text = original;
  text["job_text"] = text["job_text"].get<std::string>() + " ";
  tampered.emplace_back("job_text", text);
  json stage = original;
  stage["only_stage"] = "yaw";
  tampered.emplace_back("only_stage", stage);
  json old = original;
  old["version"] = 1;
  old.erase("inputs");
  old.erase("checksum");
  tampered.emplace_back("a version 1 checkpoint", old);
  for (const auto& [what, document] : tampered) {
    std::ofstream(checkpoint, std::ios::trunc) << document.dump();
    const CommandResult r = resume();
    EXPECT_EQ(r.exit_code, 2) << what << "\n" << r.output;
    EXPECT_NE(r.output.find("checkpoint.json"), std::string::npos) << what << "\n" << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
  // Re-indenting by hand changes no content.
  std::ofstream(checkpoint, std::ios::trunc) << original.dump(2);
  EXPECT_EQ(resume().exit_code, 0);
}

TEST_F(CliResume, ResumeOfAnEmptyPathOrWithAnotherOutExitsTwo) {
  // Run in a directory of its own, under a timeout: taken for no --resume, "" started the
  // paper job into ./out.
  const std::string cwd = dir.file("cwd");
  std::filesystem::create_directories(cwd);
  const std::string command =
      "cd " + cwd + " && timeout 20 " + std::string(LADRC_CLI_PATH) + " tune --resume \"\" --quiet 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2) << output;
  EXPECT_NE(output.find("--resume"), std::string::npos) << output;
  EXPECT_TRUE(std::filesystem::is_empty(cwd));
  const std::string other = dir.file("other");
  const CommandResult elsewhere = resume(" --out " + other);
  EXPECT_EQ(elsewhere.exit_code, 2) << elsewhere.output;
  EXPECT_NE(elsewhere.output.find("--out"), std::string::npos) << elsewhere.output;
  EXPECT_FALSE(std::filesystem::exists(other));
  EXPECT_EQ(read_text(checkpoint), pristine);
}

// The checksum as the tool computes it (tuning/checkpoint.cpp), so that a test can make an
// edit the checksum alone would not catch.
json with_checksum(json document) {
  document.erase("checksum");
  document["checksum"] = config::hash_hex(config::fnv1a64(document.dump()));
  return document;
}

TEST_F(CliResume, CheckpointOfAnotherBuildExitsTwoNamingBothVersions) {
  const json original = json::parse(pristine);
  ASSERT_TRUE(original.contains("tool_version"));
  json other = original;
  other["tool_version"] = "0.0.9 (build 0123456789ab)";
  std::ofstream(checkpoint, std::ios::trunc) << with_checksum(other).dump();
  const CommandResult r = resume();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("written by ladrc-tune 0.0.9 (build 0123456789ab), this is ladrc-tune "), std::string::npos)
      << r.output;
  // The same document with the build's own identity resumes: the edit, not the checksum, was refused.
  std::ofstream(checkpoint, std::ios::trunc) << with_checksum(original).dump();
  EXPECT_EQ(resume().exit_code, 0);
}

TEST_F(CliResume, ResumeOfALockedDirectoryExitsTwoNamingTheHolderBeforeReadingTheCheckpoint) {
  // A damaged checkpoint under a held lock: the run holding it may be mid-way through writing
  // it, so the lock is what a second run must report.
  std::ofstream(checkpoint, std::ios::trunc) << "{ not yet";
  {
    const output::DirectoryLock held(out, "--out");
    const CommandResult r = resume();
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(std::to_string(::getpid())), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("not valid JSON"), std::string::npos) << r.output;
  }
  const CommandResult unlocked = resume();
  EXPECT_EQ(unlocked.exit_code, 2) << unlocked.output;
  EXPECT_NE(unlocked.output.find("checkpoint.json"), std::string::npos) << unlocked.output;
}

}  // namespace
}  // namespace ladrc
