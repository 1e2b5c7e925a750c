// The closed loop as a whole: equilibrium, determinism of the noise, divergence handling,
// and the hand-picked gains flying every shipped scenario.

#include "simulation/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "config/gains_file.hpp"
#include "config/scenario_loader.hpp"
#include "objectives/controller_setup.hpp"
#include "objectives/cost.hpp"
#include "test_support.hpp"

namespace ladrc::objectives {
namespace {

const plant::QuadrotorParams kNominal;

simulation::Scenario hover_at(double z, double duration) {
  simulation::Scenario s;
  s.name = "hover";
  s.duration = duration;
  s.initial_state[plant::kZ] = z;
  s.references[static_cast<int>(simulation::Channel::kZ)].initial = z;
  return s;
}

// Ten seconds of hover at the reference at 1 m: no channel leaves it by more than 1e-9.
template <class Cascade>
void expect_hover_stays_still(const Cascade& cascade) {
  const simulation::PreparedScenario p = simulation::prepare_scenario(hover_at(1.0, 10.0), kNominal);
  const simulation::RolloutMetrics m = simulation::fly(p, cascade);
  EXPECT_FALSE(m.diverged);
  for (int c = 0; c < simulation::kChannelCount; ++c)
    EXPECT_LT(m.channels[c].max_abs_error, 1e-9) << simulation::kChannelNames[c];
}

TEST(ClosedLoop, LadrcHoverAtTheReferenceStaysExactlyStill) {
  expect_hover_stays_still(make_ladrc_cascade(kNominal, config::hand_picked_gains().ladrc));
}

TEST(ClosedLoop, PidHoverAtTheReferenceStaysExactlyStill) {
  expect_hover_stays_still(make_pid_cascade(kNominal, config::hand_picked_gains().pid));
}

TEST(ClosedLoop, SameNoiseSeedGivesIdenticalFlightsAndAnotherSeedDoesNot) {
  simulation::Scenario s = hover_at(1.0, 5.0);
  s.noise.level = 0.05;
  s.noise.seed = 11;
  const auto cascade = make_ladrc_cascade(kNominal, config::hand_picked_gains().ladrc);
  const simulation::RolloutMetrics a = simulation::fly(simulation::prepare_scenario(s, kNominal), cascade);
  const simulation::RolloutMetrics b = simulation::fly(simulation::prepare_scenario(s, kNominal), cascade);
  s.noise.seed = 12;
  const simulation::RolloutMetrics c = simulation::fly(simulation::prepare_scenario(s, kNominal), cascade);
  const int z = static_cast<int>(simulation::Channel::kZ);
  EXPECT_EQ(a.channels[z].itae, b.channels[z].itae);
  EXPECT_GT(a.channels[z].itae, 0.0);
  EXPECT_NE(a.channels[z].itae, c.channels[z].itae);
}

TEST(ClosedLoop, UnstableGainsEndEarlyWithAFinitePenalty) {
  simulation::Scenario s = hover_at(1.0, 10.0);
  s.initial_state[plant::kPhi] = 0.05;
  LadrcGainSet gains = config::hand_picked_gains().ladrc;
  // An Euler observer at w0 Ts = 3 is unstable on its own (stable only below 2).
  for (control::Loop l : {control::Loop::kPhi, control::Loop::kTheta}) gains[control::loop_index(l)].w0 = 300.0;
  const auto cascade = make_ladrc_cascade(kNominal, gains, control::EsoDiscretisation::kEuler);
  const simulation::RolloutMetrics m = simulation::fly(simulation::prepare_scenario(s, kNominal), cascade);
  ASSERT_TRUE(m.diverged);
  EXPECT_LT(m.flown_time, s.duration);
  const double cost = rollout_cost(CostSpec{}, m);
  EXPECT_TRUE(std::isfinite(cost));
  EXPECT_GE(cost, CostSpec{}.divergence_penalty);
}

TEST(ClosedLoop, EarlierDivergenceCostsMore) {
  simulation::RolloutMetrics early, late;
  early.diverged = late.diverged = true;
  early.duration = late.duration = 10.0;
  early.divergence_time = 1.0;
  late.divergence_time = 9.0;
  EXPECT_GT(rollout_cost(CostSpec{}, early), rollout_cost(CostSpec{}, late));
  EXPECT_LE(rollout_cost(CostSpec{}, early), 2.0 * CostSpec{}.divergence_penalty);
}

TEST(ClosedLoop, GroundImpactIsDetected) {
  simulation::Scenario s = hover_at(0.0, 5.0);
  s.references[static_cast<int>(simulation::Channel::kZ)].initial = -5.0;  // asked to fly into the ground
  const auto cascade = make_ladrc_cascade(kNominal, config::hand_picked_gains().ladrc);
  const simulation::RolloutMetrics m = simulation::fly(simulation::prepare_scenario(s, kNominal), cascade);
  ASSERT_TRUE(m.diverged);
  EXPECT_EQ(m.reason, simulation::DivergenceReason::kGroundImpact);
}

TEST(ClosedLoop, HandPickedGainsFlyEveryShippedScenarioWithBothControllers) {
  int flown = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::source_path("configs/scenarios"))) {
    if (entry.path().extension() != ".json") continue;
    const config::LoadedScenario loaded = config::load_scenario(entry.path().string());
    const simulation::PreparedScenario p = simulation::prepare_scenario(loaded.scenario, loaded.plant);
    const simulation::RolloutMetrics ladrc =
        simulation::fly(p, make_ladrc_cascade(loaded.plant, config::hand_picked_gains().ladrc));
    const simulation::RolloutMetrics pid =
        simulation::fly(p, make_pid_cascade(loaded.plant, config::hand_picked_gains().pid));
    EXPECT_FALSE(ladrc.diverged) << entry.path() << " LADRC: " << simulation::divergence_reason_name(ladrc.reason);
    EXPECT_FALSE(pid.diverged) << entry.path() << " PID: " << simulation::divergence_reason_name(pid.reason);
    ++flown;
  }
  EXPECT_GE(flown, 8);
}

TEST(ClosedLoop, EulerObserverDivergesWhereZohFlies) {
  // DESIGN.md: joined to the sampled attitude plant, the Euler ESO loses stability near
  // w0 Ts = 0.86 at wc = 15. At w0 Ts = 1.2 the ZOH observer still flies the attitude steps.
  config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_attitude_steps.json"));
  LadrcGainSet gains = config::hand_picked_gains().ladrc;
  for (control::Loop l : {control::Loop::kTheta, control::Loop::kPhi}) {
    gains[control::loop_index(l)].w0 = 120.0;
    gains[control::loop_index(l)].wc = 15.0;
  }
  const simulation::PreparedScenario p = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  const simulation::RolloutMetrics zoh =
      simulation::fly(p, make_ladrc_cascade(loaded.plant, gains, control::EsoDiscretisation::kZeroOrderHold));
  const simulation::RolloutMetrics euler =
      simulation::fly(p, make_ladrc_cascade(loaded.plant, gains, control::EsoDiscretisation::kEuler));
  EXPECT_FALSE(zoh.diverged);
  EXPECT_TRUE(euler.diverged);
}

}  // namespace
}  // namespace ladrc::objectives
