// The closed loop as a whole: equilibrium, determinism of the noise, divergence handling,
// and the hand-picked gains flying every shipped scenario.

#include "simulation/closed_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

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

// Per period: the true state and what the controller acted on, for the delay test.
struct SeenRecorder {
  std::vector<plant::StateVector> states;
  std::vector<std::array<double, plant::kStateSize>> seen;
  std::vector<plant::RotorVector> commanded, actual;
  template <class Record>
  void record(const Record& r) {
    states.push_back(r.state);
    std::array<double, plant::kStateSize> y;
    for (int i = 0; i < plant::kStateSize; ++i) y[i] = r.measurement.*control::kMeasurementSignals<double>[i];
    seen.push_back(y);
    commanded.push_back(r.rotor_speeds);
    actual.push_back(r.actual_rotor_speeds);
  }
};

TEST(ClosedLoop, ControllerAtPeriodKSeesTheStateOfPeriodKMinusTheDelay) {
  config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_attitude_steps.json"));  // noise-free
  for (const int delay : {1, 3, plant::kMaxMeasurementDelay}) {
    loaded.plant.measurement_delay = delay;
    const simulation::PreparedScenario p = simulation::prepare_scenario(loaded.scenario, loaded.plant);
    SeenRecorder rec;
    simulation::fly(p, make_ladrc_cascade(loaded.plant, config::hand_picked_gains().ladrc), rec);
    ASSERT_GT(rec.states.size(), 400u);
    for (std::size_t k = 0; k < rec.states.size(); ++k) {
      const std::size_t from = k >= static_cast<std::size_t>(delay) ? k - delay : 0;  // y[0] until k = d
      for (int i = 0; i < plant::kStateSize; ++i)
        ASSERT_EQ(rec.seen[k][i], rec.states[from][i])
            << "delay " << delay << ", period " << k << " " << plant::kStateNames[i];
    }
  }
}

TEST(ClosedLoop, ZeroThrustCommandHoldsEveryRotorAtIdleAndCountsAsSaturated) {
  plant::QuadrotorParams idle = kNominal;
  idle.rotor_speed_min = 250.0;
  const simulation::RotorAllocation<double> a =
      simulation::allocate_rotors<double>(idle.airframe().mixer(), {0.0, 0.0, 0.0, 0.0});
  for (const double w : a.speeds) EXPECT_EQ(w, 250.0);
  EXPECT_TRUE(a.saturated);
  const simulation::RotorAllocation<double> hover =
      simulation::allocate_rotors<double>(idle.airframe().mixer(), {idle.mass * idle.gravity, 0.0, 0.0, 0.0});
  EXPECT_FALSE(hover.saturated);
  // A descent commanded hard enough to cut thrust: every rotor stays at idle, never below.
  simulation::Scenario s = hover_at(5.0, 3.0);
  s.references[static_cast<int>(simulation::Channel::kZ)].initial = 0.5;
  const simulation::PreparedScenario p = simulation::prepare_scenario(s, idle);
  SeenRecorder rec;
  const simulation::RolloutMetrics m =
      simulation::fly(p, make_ladrc_cascade(idle, config::hand_picked_gains().ladrc), rec);
  double lowest = INFINITY;
  for (const plant::RotorVector& w : rec.commanded) lowest = std::min(lowest, w.minCoeff());
  EXPECT_EQ(lowest, 250.0);
  EXPECT_GT(m.saturation_fraction, 0.0);
}

TEST(ClosedLoop, LaggedRotorsStartAtHoverAndTrailTheirCommands) {
  plant::QuadrotorParams lagged = kNominal;
  lagged.motor_time_constant = 0.05;
  simulation::Scenario s = hover_at(1.0, 3.0);
  s.references[static_cast<int>(simulation::Channel::kZ)].initial = 2.0;  // a climb from hover at 1 m
  const simulation::PreparedScenario p = simulation::prepare_scenario(s, lagged);
  SeenRecorder rec;
  simulation::fly(p, make_ladrc_cascade(lagged, config::hand_picked_gains().ladrc), rec);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(rec.actual[0][i], lagged.hover_rotor_speed());
  // The first period's command is above hover; a period later the rotors have moved a
  // fraction 1 - e^(-Ts/tau) of the way (to RK4's accuracy, the command held).
  const double w0 = rec.commanded[0][0], wa0 = rec.actual[0][0];
  ASSERT_GT(w0, wa0 + 1.0);
  EXPECT_NEAR(rec.actual[1][0], w0 + (wa0 - w0) * std::exp(-0.01 / 0.05), 1e-5 * (w0 - wa0));
}

}  // namespace
}  // namespace ladrc::objectives
