// `ladrc-tune simulate` as a user runs it: every shipped scenario, the outputs, and bad
// input answered with exit code 2, the file and the field, and nothing written.

#include <gtest/gtest.h>
#include <cmath>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "simulation/scenario.hpp"
#include "test_support.hpp"

namespace {

using namespace ladrc::testing;

TEST(CliSimulate, EveryShippedScenarioRunsWithBothControllers) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("configs/scenarios"))) {
    for (const char* controller : {"ladrc", "pid"}) {
      const auto r = run_cli("simulate " + entry.path().string() + " --controller " + controller);
      EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
      EXPECT_NE(r.output.find("without diverging"), std::string::npos) << entry.path() << "\n" << r.output;
    }
    ++count;
  }
  EXPECT_GE(count, 8);
}

TEST(CliSimulate, WritesMetricsJsonWithEveryTrackedChannel) {
  TempDir dir;
  const auto r = run_cli("simulate " + source_path("configs/scenarios/paper_hover_noise.json") + " --quiet --metrics " +
                         dir.file("m.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.output.empty());
  const auto j = nlohmann::json::parse(ladrc::testing::read_text(dir.file("m.json")));
  EXPECT_EQ(j["scenario"], "paper_hover_noise");
  EXPECT_FALSE(j["diverged"].get<bool>());
  for (const char* c : {"x", "y", "z", "psi"}) EXPECT_TRUE(j["channels"].contains(c)) << c;
  EXPECT_GT(j["channels"]["x"]["itae"].get<double>(), 0.0);
}

TEST(CliSimulate, ReportsAndWritesTheRotorStepAndTiltFigures) {
  TempDir dir;
  const auto r = run_cli("simulate " + source_path("configs/scenarios/paper_hover_noise.json") + " --metrics " +
                         dir.file("m.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line :
       {"rotor speed change per period: RMS ", "attitude: max |phi| ", "beyond the tilt limit 0.5 rad"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  const auto j = nlohmann::json::parse(ladrc::testing::read_text(dir.file("m.json")));
  // A noisy hover moves the rotors and tilts; the hand-picked gains stay within the limit.
  for (const char* key : {"rotor_rate_rms", "max_rotor_step", "max_abs_phi", "max_abs_theta"})
    EXPECT_GT(j[key].get<double>(), 0.0) << key;
  EXPECT_GE(j["tilt_excess"].get<double>(), 0.0);
  EXPECT_EQ(j["tilt_limit"].get<double>(), 0.5);
  EXPECT_GE(j["max_rotor_step"].get<double>(), j["rotor_rate_rms"].get<double>());
  // The four command axes' parts of the RMS: each moves under noise, their squares add up.
  double squares = 0.0;
  for (const char* axis : {"thrust", "roll", "pitch", "yaw"}) {
    const double part = j["rotor_rate_rms_by_axis"][axis].get<double>();
    EXPECT_GT(part, 0.0) << axis;
    squares += part * part;
  }
  EXPECT_NEAR(std::sqrt(squares), j["rotor_rate_rms"].get<double>(), 1e-9 * j["rotor_rate_rms"].get<double>());
  EXPECT_NE(r.output.find("RMS by command axis: thrust "), std::string::npos) << r.output;
}

TEST(CliSimulate, UnknownKeyExitsTwoNamingFileFieldAndSuggestion) {
  TempDir dir;
  const std::string bad = dir.write("bad.json", R"({"duration": 5, "refrences": {}})");
  const auto r = run_cli("simulate " + bad + " --trace " + dir.file("t.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/refrences"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean \"references\""), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("t.csv")));
}

TEST(CliSimulate, WrongTypeIsReportedWithItsJsonPointer) {
  TempDir dir;
  const std::string bad =
      dir.write("bad.json", R"({"duration": 5, "references": {"z": {"steps": [{"t": "3", "value": 1}]}}})");
  const auto r = run_cli("simulate " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/references/z/steps/0/t: must be a number"), std::string::npos) << r.output;
}

TEST(CliSimulate, EveryProblemOfAFileIsReportedAtOnce) {
  TempDir dir;
  const std::string bad =
      dir.write("bad.json", R"({"duration": -1, "faults": [{"rotor": 7, "alpha": 0.5}], "noise": {"level": "high"}})");
  const auto r = run_cli("simulate " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/duration"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/faults/0/rotor"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/noise/level"), std::string::npos) << r.output;
}

TEST(CliSimulate, MalformedOrMissingFilesExitTwo) {
  TempDir dir;
  const std::string truncated = dir.write("truncated.json", R"({"duration": 5, "references": {)");
  const std::string empty = dir.write("empty.json", "");
  const std::string not_json = dir.write("text.json", "hover please");
  for (const std::string& path : {truncated, empty, not_json, dir.file("missing.json")}) {
    const auto r = run_cli("simulate " + path);
    EXPECT_EQ(r.exit_code, 2) << path << "\n" << r.output;
    EXPECT_NE(r.output.find(std::filesystem::path(path).filename().string()), std::string::npos) << r.output;
  }
}

TEST(CliSimulate, NonFiniteNumberIsRefused) {
  TempDir dir;
  const std::string bad = dir.write("big.json", R"({"duration": 1e400})");
  const auto r = run_cli("simulate " + bad);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("big.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1e400"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot read a value at /duration"), std::string::npos) << r.output;
}

TEST(CliSimulate, BadArgumentsExitTwo) {
  const std::string scenario = source_path("configs/scenarios/paper_hover_noise.json");
  EXPECT_EQ(run_cli("simulate " + scenario + " --controller lqr").exit_code, 2);
  EXPECT_EQ(run_cli("simulate " + scenario + " --eso tustin").exit_code, 2);
  EXPECT_EQ(run_cli("simulate").exit_code, 2);
  EXPECT_EQ(run_cli("simulate " + scenario + " --no-such-flag").exit_code, 2);
  const auto r = run_cli("simulate " + scenario + " --trace /nonexistent-dir/t.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent-dir"), std::string::npos) << r.output;
}

TEST(CliSimulate, BadGainsFileExitsTwoNamingTheLoop) {
  TempDir dir;
  const std::string gains = dir.write(
      "g.json",
      R"({"format": "ladrc-gains", "version": 1, "controllers": {"tehta": {"order": 2, "b0": 1, "w0": 1, "wc": 1}}})");
  const auto r = run_cli("simulate " + source_path("configs/scenarios/paper_hover_noise.json") + " --gains " + gains);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/controllers/tehta"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean \"theta\""), std::string::npos) << r.output;
}

TEST(CliSimulate, OverflowingMetricIsWrittenAsInfNotAsNull) {
  TempDir dir;
  auto scenario =
      nlohmann::json::parse(ladrc::testing::read_text(source_path("configs/scenarios/paper_mass_plus30.json")));
  scenario["references"]["z"] = 1e200;  // finite; its squared error is not
  const std::string path = dir.write("far.json", scenario.dump());
  const auto r = run_cli("simulate " + path + " --quiet --metrics " + dir.file("m.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto metrics = nlohmann::json::parse(ladrc::testing::read_text(dir.file("m.json")));
  EXPECT_EQ(metrics["channels"]["z"]["ise"], "inf") << metrics.dump(2);
  EXPECT_TRUE(metrics["channels"]["z"]["iae"].is_number()) << metrics.dump(2);
}

TEST(CliSimulate, GainsFileOverridesOnlyTheLoopsItLists) {
  TempDir dir;
  const std::string scenario = source_path("configs/scenarios/paper_mass_plus30.json");
  const auto hand = nlohmann::json::parse(ladrc::testing::read_text(source_path("configs/gains/hand_picked.json")));
  nlohmann::json only_psi = {
      {"format", "ladrc-gains"}, {"version", 1}, {"controllers", {{"psi", hand["controllers"]["psi"]}}}};
  const std::string same_yaw = dir.write("same.json", only_psi.dump());
  only_psi["controllers"]["psi"]["wc"] = hand["controllers"]["psi"]["wc"].get<double>() / 4.0;
  const std::string slow_yaw = dir.write("slow.json", only_psi.dump());
  ASSERT_EQ(run_cli("simulate " + scenario + " --quiet --metrics " + dir.file("a.json")).exit_code, 0);
  ASSERT_EQ(
      run_cli("simulate " + scenario + " --quiet --gains " + same_yaw + " --metrics " + dir.file("b.json")).exit_code,
      0);
  ASSERT_EQ(
      run_cli("simulate " + scenario + " --quiet --gains " + slow_yaw + " --metrics " + dir.file("c.json")).exit_code,
      0);
  const auto a = nlohmann::json::parse(ladrc::testing::read_text(dir.file("a.json")));
  const auto b = nlohmann::json::parse(ladrc::testing::read_text(dir.file("b.json")));
  const auto c = nlohmann::json::parse(ladrc::testing::read_text(dir.file("c.json")));
  // Listing one loop with its built-in values changes nothing: the others kept theirs.
  EXPECT_EQ(a["channels"], b["channels"]);
  // A yaw loop four times slower rises later.
  EXPECT_GT(c["channels"]["psi"]["rise_time"].get<double>(), 2.0 * a["channels"]["psi"]["rise_time"].get<double>());
}

TEST(CliSimulate, HelpGivesTheFaultProcessorsFilterDefaultItFliesWith) {
  const auto r = run_cli("simulate --help");
  EXPECT_EQ(r.exit_code, 0);
  std::ostringstream expected;
  expected << "else " << ladrc::simulation::FaultProcessorSpec{}.filter_tau << ";";
  EXPECT_NE(r.output.find(expected.str()), std::string::npos) << r.output;
}

}  // namespace
