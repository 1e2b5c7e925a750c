// What `tune` promises a cluster user without MPI in the picture: gains.json depends on the
// job and seed only (so runs on any rank or thread count can be compared with cmp), and the
// MPI options are validated like every other.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace {

using namespace ladrc::testing;
using Json = nlohmann::json;

TEST(TuneClusterCli, GainsJsonRecordsTheThreadsSettingAndNoWallTime) {
  TempDir dir;
  const std::string job = source_path("configs/quick.json");
  ASSERT_EQ(run_cli("tune " + job + " --stage yaw --quiet --out " + dir.file("default")).exit_code, 0);
  ASSERT_EQ(run_cli("tune " + job + " --stage yaw --quiet --threads 1 --out " + dir.file("one")).exit_code, 0);
  const Json provenance = Json::parse(read_text(dir.file("default/gains.json")))["provenance"];
  EXPECT_EQ(provenance["threads"], 0);  // the job's setting: every core, however many there are
  EXPECT_FALSE(provenance.contains("wall_seconds"));
  EXPECT_EQ(Json::parse(read_text(dir.file("one/gains.json")))["provenance"]["threads"], 1);
  // Same job, seed and setting: the same file, byte for byte, run after run.
  ASSERT_EQ(run_cli("tune " + job + " --stage yaw --quiet --out " + dir.file("again")).exit_code, 0);
  EXPECT_EQ(read_text(dir.file("default/gains.json")), read_text(dir.file("again/gains.json")));
  // The wall time is still reported, in the table.
  EXPECT_NE(read_text(dir.file("default/table.md")).find(" thread(s) in "), std::string::npos);
}

TEST(TuneClusterCli, RankTimeoutMustBeAPositiveNumberOfSeconds) {
  TempDir dir;
  for (const char* bad : {"0", "-1", "inf", "nan"}) {
    const auto r =
        run_cli("tune " + source_path("configs/quick.json") + " --rank-timeout " + bad + " --out " + dir.file("out"));
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--rank-timeout"), std::string::npos) << r.output;
  }
}

}  // namespace
