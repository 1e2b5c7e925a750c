// Output safety (issue 10, item 5): what a job or the command line names and what reaches
// generated code, file names or a shell is validated; outputs are replaced atomically.
// (An interrupted run leaving the previous outputs intact: tests/cli_tune_test.cpp.)

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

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

TEST(OutputSafety, SuccessfulRunLeavesNoTemporaryFilesAndReplacesOutputsWhole) {
  TempDir dir;
  const std::string job = dir.write("job.json", small_job(dir).dump(2));
  const std::string out = dir.file("out");
  fs::create_directory(out);
  dir.write("out/gains.json", "previous\n");
  ASSERT_EQ(run_cli("tune " + job + " --quiet --out " + out).exit_code, 0);
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  const json gains = json::parse(read_text(out + "/gains.json"));
  EXPECT_TRUE(gains.contains("controllers"));
}

}  // namespace
}  // namespace ladrc
