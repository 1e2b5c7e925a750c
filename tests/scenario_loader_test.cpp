// The scenario loader (config/scenario_loader.cpp): where it reports a problem.

#include <gtest/gtest.h>

#include <string>

#include "config/input_error.hpp"
#include "config/json_reader.hpp"
#include "config/scenario_loader.hpp"
#include "test_support.hpp"

namespace ladrc {
namespace {

using config::Json;

std::string problems_of(const Json& scenario) {
  try {
    config::load_scenario_json(scenario, "weird.json", "weird");
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLoader, ReportsAnUnknownKeyAsAnEscapedJsonPointer) {
  Json scenario = config::read_json_file(testing::source_path("configs/scenarios/paper_hover_noise.json"));
  ASSERT_EQ(problems_of(scenario), "");
  scenario["we/ird~key"] = 1;
  scenario["noise"]["a/b"] = 2;
  const std::string message = problems_of(scenario);
  EXPECT_NE(message.find("weird.json:/we~1ird~0key: unknown key \"we/ird~key\""), std::string::npos) << message;
  EXPECT_NE(message.find("weird.json:/noise/a~1b: unknown key \"a/b\""), std::string::npos) << message;
}

TEST(ScenarioLoader, ReportsACrossFieldRuleAtThePathValidateNames) {
  // validate()'s "divergence/max_tilt" is a path below the scenario, not one key "divergence/max_tilt".
  Json scenario = config::read_json_file(testing::source_path("configs/scenarios/paper_hover_noise.json"));
  scenario["metrics"] = {{"rise_low", 0.95}, {"rise_high", 0.9}};
  const std::string message = problems_of(scenario);
  EXPECT_NE(message.find("weird.json:/metrics/rise_low: must satisfy"), std::string::npos) << message;
}

TEST(ScenarioLoader, ListsTheAcceptedDisturbanceChannelsAndKindsOfAWrongOne) {
  Json scenario = config::read_json_file(testing::source_path("configs/scenarios/paper_disturbance.json"));
  ASSERT_EQ(problems_of(scenario), "");
  scenario["disturbances"] = Json::array(
      {{{"channel", "surge"}, {"kind", "step"}, {"amplitude", 1.0}}, {{"kind", "ramp"}, {"amplitude", 1.0}}});
  const std::string message = problems_of(scenario);
  for (const char* expected :
       {":/disturbances/0/channel: unknown disturbance channel \"surge\"; expected one of roll pitch yaw x y z",
        ":/disturbances/1/channel: is required: one of roll pitch yaw x y z",
        ":/disturbances/1/kind: unknown disturbance kind \"ramp\"; expected one of constant step pulse sine"})
    EXPECT_NE(message.find(expected), std::string::npos) << expected << "\n" << message;
}

TEST(ScenarioLoader, NamesEachBadRealismKeyOfThePlantBlockAtItsPointer) {
  Json scenario = config::read_json_file(testing::source_path("configs/scenarios/paper_hover_noise.json"));
  scenario["plant"] = {{"motor_time_constant", -1.0}, {"measurement_delay", 17}, {"rotor_speed_min", "fast"}};
  const std::string message = problems_of(scenario);
  for (const char* pointer : {"weird.json:/plant/motor_time_constant:", "weird.json:/plant/measurement_delay:",
                              "weird.json:/plant/rotor_speed_min:"})
    EXPECT_NE(message.find(pointer), std::string::npos) << pointer << "\n" << message;
  scenario["plant"] = {{"rotor_accel_max", 3000.0}};
  const std::string needs = problems_of(scenario);
  EXPECT_NE(needs.find("weird.json:/plant/rotor_accel_max: limits a lagging rotor's acceleration"), std::string::npos)
      << needs;
  scenario["plant"] = {
      {"motor_time_constant", 0.03}, {"rotor_accel_max", 3000.0}, {"measurement_delay", 2}, {"rotor_speed_min", 300.0}};
  EXPECT_EQ(problems_of(scenario), "");
  const config::LoadedScenario loaded = config::load_scenario_json(scenario, "weird.json", "weird");
  EXPECT_EQ(loaded.plant.motor_time_constant, 0.03);
  EXPECT_EQ(loaded.plant.rotor_accel_max, 3000.0);
  EXPECT_EQ(loaded.plant.measurement_delay, 2);
  EXPECT_EQ(loaded.plant.rotor_speed_min, 300.0);
}

}  // namespace
}  // namespace ladrc
