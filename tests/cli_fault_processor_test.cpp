// The fault processor on the command line: the scenario key, the --fault-processor switch,
// the trace columns Uc1..Uc4, the sweep, and bad input answered with exit code 2.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace {

using namespace ladrc::testing;

const char* kHover = R"({"duration": 3, "initial_state": {"z": 1}, "references": {"z": 1},
  "faults": [{"rotor": 2, "alpha": 0.8, "start": 1.0}], "fault_processor": {"enabled": true, "filter_tau": 0.2}})";

TEST(CliFaultProcessor, ScenarioKeyAndSwitchDecideTheProcessor) {
  TempDir dir;
  const std::string scenario = dir.write("fp.json", kHover);
  auto r = run_cli("simulate " + scenario + " --quiet --metrics " + dir.file("on.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto j = nlohmann::json::parse(read_text(dir.file("on.json")));
  EXPECT_TRUE(j["fault_processor"]["enabled"].get<bool>());
  EXPECT_EQ(j["fault_processor"]["filter_tau"].get<double>(), 0.2);
  EXPECT_TRUE(j.contains("fault_recovery"));
  r = run_cli("simulate " + scenario + " --fault-processor off --quiet --metrics " + dir.file("off.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  j = nlohmann::json::parse(read_text(dir.file("off.json")));
  EXPECT_FALSE(j["fault_processor"]["enabled"].get<bool>());
}

TEST(CliFaultProcessor, TraceHasTheMixerCommandsAsUAndTheCascadeOnesAsUc) {
  TempDir dir;
  const std::string scenario = dir.write("fp.json", kHover);
  for (const char* mode : {"on", "off"}) {
    const std::string trace = dir.file(std::string(mode) + ".csv");
    const auto r = run_cli("simulate " + scenario + " --fault-processor " + mode + " --quiet --trace " + trace);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string text = read_text(trace);
    const std::string header = trace_header(text);
    for (const char* c : {",U1,", ",U4,", ",Uc1,", ",Uc2,", ",Uc3,", ",Uc4,"})
      EXPECT_NE(header.find(c), std::string::npos) << c;
  }
}

TEST(CliFaultProcessor, SweepPrintsTheLargestLossPerRotor) {
  TempDir dir;
  const std::string scenario = dir.write("fp.json", kHover);
  const auto r =
      run_cli("simulate " + scenario + " --fault-sweep --sweep-step 30 --threads 2 --fault-time 1 --sweep-json " +
              dir.file("sweep.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("largest loss flown"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(read_text(dir.file("sweep.json")));
  EXPECT_EQ(j["losses"].size(), 3u);  // 0, 30, 60 %
  EXPECT_EQ(j["cells"].size(), 4u * 3u * 2u);
  EXPECT_EQ(j["largest_loss_flown"].size(), 4u);
}

TEST(CliFaultProcessor, BadInputExitsTwoNamingTheFieldOrFlag) {
  TempDir dir;
  const std::string typo = dir.write("typo.json", R"({"fault_processor": {"enabled": true, "filter_tua": 0.1}})");
  const auto r = run_cli("simulate " + typo);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/fault_processor/filter_tua"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean \"filter_tau\""), std::string::npos) << r.output;

  expect_refused("simulate " + dir.write("type.json", R"({"fault_processor": {"enabled": "yes"}})"),
                 "/fault_processor/enabled: must be true or false");
  expect_refused("simulate " + dir.write("tau.json", R"({"fault_processor": {"filter_tau": -1}})"),
                 "/fault_processor/filter_tau");

  const std::string ok = source_path("configs/scenarios/paper_rotor_fault.json");
  expect_refused("simulate " + ok + " --fault-processor maybe", "--fault-processor");
  expect_refused("simulate " + ok + " --filter-tau -2", "--filter-tau");
  expect_refused("simulate " + ok + " --sweep-step 5", "--sweep-step: only with --fault-sweep");
  expect_refused("simulate " + ok + " --fault-sweep --sweep-step 0", "--sweep-step");
  expect_refused("simulate " + ok + " --fault-sweep --fault-time 99", "--fault-time");
}

}  // namespace
