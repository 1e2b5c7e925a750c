// The real airframes the project ships (configs/airframes/, docs/airframes.md) fly their own
// scaled scenarios with the gains their jobs tuned (configs/gains/<airframe>_tuned.json):
// with motor lag, idle speed and measurement delay, no flight diverges and no rotor sits on
// a clamp for more than 1 % of the periods (issue 18 point 4). The noisy scenarios are also
// flown on draws the tuning never saw.

#include <gtest/gtest.h>

#include <string>

#include "config/airframe_file.hpp"
#include "config/gains_file.hpp"
#include "config/scenario_loader.hpp"
#include "objectives/controller_setup.hpp"
#include "simulation/closed_loop.hpp"
#include "test_support.hpp"

namespace ladrc {
namespace {

using testing::source_path;

constexpr double kMaxSaturationFraction = 0.01;
// Noise seeds beyond the jobs' training draws (1-4, 3-6) and their validation draws.
constexpr std::uint64_t kUnseenSeeds[] = {5001, 5002, 5003};

TEST(PaperAirframeFile, EqualsTheBuiltInTable1SoThatAJobNamingItFliesAsBefore) {
  const plant::QuadrotorParams file = config::load_airframe_file(source_path("configs/airframes/paper.json")).plant;
  const plant::QuadrotorParams table1;
  EXPECT_EQ(file.mass, table1.mass);
  EXPECT_EQ(file.gravity, table1.gravity);
  EXPECT_EQ(file.arm_length, table1.arm_length);
  EXPECT_EQ(file.thrust_coeff, table1.thrust_coeff);
  EXPECT_EQ(file.torque_coeff, table1.torque_coeff);
  EXPECT_EQ(file.inertia_x, table1.inertia_x);
  EXPECT_EQ(file.inertia_y, table1.inertia_y);
  EXPECT_EQ(file.inertia_z, table1.inertia_z);
  EXPECT_EQ(file.rotor_inertia, table1.rotor_inertia);
  EXPECT_EQ(file.sample_time, table1.sample_time);
  EXPECT_EQ(file.rotor_speed_max, table1.rotor_speed_max);
  EXPECT_EQ(file.rotor_speed_min, table1.rotor_speed_min);
  EXPECT_EQ(file.motor_time_constant, table1.motor_time_constant);
  EXPECT_EQ(file.rotor_accel_max, table1.rotor_accel_max);
  EXPECT_EQ(file.measurement_delay, table1.measurement_delay);
  EXPECT_EQ(file.substeps, table1.substeps);
}

// The parameter: an airframe's stem, naming its airframe file, scenarios and tuned gains.
class ShippedAirframeTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedAirframeTest, TunedGainsRecordTheAirframeFileTheyWereTunedFor) {
  const std::string name = GetParam();
  const config::AirframeFile airframe = config::load_airframe_file(source_path("configs/airframes/" + name + ".json"));
  const config::GainsFile gains = config::load_gains_file(source_path("configs/gains/" + name + "_tuned.json"));
  ASSERT_TRUE(gains.airframe.has_value()) << name << "_tuned.json has no airframe section";
  const plant::QuadrotorParams& a = airframe.plant;
  const plant::QuadrotorParams& g = *gains.airframe;
  EXPECT_EQ(g.mass, a.mass);
  EXPECT_EQ(g.inertia_x, a.inertia_x);
  EXPECT_EQ(g.thrust_coeff, a.thrust_coeff);
  EXPECT_EQ(g.sample_time, a.sample_time);
  EXPECT_EQ(g.max_rotor_speed(), a.max_rotor_speed());
  EXPECT_EQ(g.rotor_speed_min, a.rotor_speed_min);
  EXPECT_EQ(g.motor_time_constant, a.motor_time_constant);
  EXPECT_EQ(g.measurement_delay, a.measurement_delay);
  // What this suite is for: a real airframe carries the realism the paper's model lacks.
  EXPECT_GT(a.motor_time_constant, 0.0);
  EXPECT_GT(a.measurement_delay, 0);
}

TEST_P(ShippedAirframeTest, TunedGainsFlyHoverStepAndDisturbanceWithoutDivergingOrSaturating) {
  const std::string name = GetParam();
  const config::AirframeFile airframe = config::load_airframe_file(source_path("configs/airframes/" + name + ".json"));
  const config::GainsFile gains = config::load_gains_file(source_path("configs/gains/" + name + "_tuned.json"));
  const auto cascade = objectives::make_ladrc_cascade(airframe.plant, gains.ladrc);
  int flown = 0;
  for (const char* kind : {"hover_noise", "step", "disturbance"}) {
    const std::string file = source_path("configs/scenarios/" + name + "_" + kind + ".json");
    const config::LoadedScenario loaded = config::load_scenario(file, airframe.plant);
    std::vector<simulation::Scenario> flights{loaded.scenario};
    if (loaded.scenario.noise.enabled()) {
      for (const std::uint64_t seed : kUnseenSeeds) {
        flights.push_back(loaded.scenario);
        flights.back().noise.seed = seed;
      }
    }
    for (const simulation::Scenario& s : flights) {
      const simulation::RolloutMetrics m = simulation::fly(simulation::prepare_scenario(s, loaded.plant), cascade);
      const std::string what = file + " (noise seed " + std::to_string(s.noise.seed) + ")";
      EXPECT_FALSE(m.diverged) << what << ": " << simulation::divergence_reason_name(m.reason);
      EXPECT_LE(m.saturation_fraction, kMaxSaturationFraction) << what;
      ++flown;
    }
  }
  EXPECT_EQ(flown, 1 + 3 + 1 + 1 + 3);  // hover and disturbance are noisy, the step is not
}

std::string airframe_name(const ::testing::TestParamInfo<const char*>& param) { return param.param; }

INSTANTIATE_TEST_SUITE_P(RealAirframes, ShippedAirframeTest, ::testing::Values("crazyflie", "f450"), airframe_name);

}  // namespace
}  // namespace ladrc
