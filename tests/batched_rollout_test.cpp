// The lane-form rollout (simulation/batched_rollout.hpp) against the scalar one: on every
// shipped scenario, with the fault processor on and off, eight gain sets flown together give
// bit for bit the metrics, costs and final states of the same sets flown alone -- including
// lanes that diverge at different times, a group with padding lanes, and a group in which
// every lane diverges (the flight then stops early).

#include "simulation/batched_rollout.hpp"
#include "objectives/lane_group_cost.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "config/gains_file.hpp"
#include "config/scenario_loader.hpp"
#include "objectives/stage_objective.hpp"
#include "simulation/closed_loop.hpp"
#include "test_support.hpp"

namespace ladrc::objectives {
namespace {

using control::Loop;
using control::loop_index;

const char* const kScenarios[] = {"paper_attitude_steps", "paper_hover_noise",     "paper_disturbance",
                                  "paper_mass_plus30",    "paper_inertia_minus30", "paper_rotor_fault",
                                  "paper_ellipse",        "paper_ellipse_fault"};

simulation::PreparedScenario prepared(const std::string& name, bool fault_processor) {
  config::LoadedScenario loaded = config::load_scenario(testing::source_path("configs/scenarios/" + name + ".json"));
  loaded.scenario.fault_processor.enabled = fault_processor;
  return simulation::prepare_scenario(loaded.scenario, loaded.plant);
}

// Eight gain sets around the hand-picked ones: mild changes that fly, and attitude and yaw
// loops pushed until they lose stability at different times.
std::vector<LadrcGainSet> gain_sets() {
  const LadrcGainSet base = config::hand_picked_gains().ladrc;
  std::vector<LadrcGainSet> sets(simulation::kRolloutLanes, base);
  // Set k's changes: each loop named with the factors on its b0, w0 and wc; set 0 is the base.
  struct Scaled {
    Loop loop;
    double b0, w0, wc;
  };
  auto scale = [&](int set, std::initializer_list<Scaled> loops) {
    for (const Scaled& s : loops) {
      auto& g = sets[static_cast<std::size_t>(set)][loop_index(s.loop)];
      g.b0 *= s.b0;
      g.w0 *= s.w0;
      g.wc *= s.wc;
    }
  };
  scale(1, {{Loop::kTheta, 1.2, 1.5, 1.3}, {Loop::kPhi, 0.9, 1.2, 1.1}});
  scale(2, {{Loop::kX, 1.0, 0.7, 1.4}, {Loop::kY, 1.0, 0.8, 1.3}, {Loop::kPsi, 1.1, 2.0, 1.5}});
  scale(3, {{Loop::kZ, 1.0, 1.5, 2.0}, {Loop::kVz, 0.8, 1.5, 1.2}});
  // Slow observers under fast, high-gain laws: these diverge, at times from 0.3 s to 21 s
  // depending on the scenario (and some hold in some scenarios).
  scale(4, {{Loop::kTheta, 0.1, 0.3, 1.5}, {Loop::kPhi, 0.1, 0.3, 1.5}});
  scale(5, {{Loop::kPsi, 0.2, 0.5, 2.0}});
  scale(6, {{Loop::kTheta, 0.2, 0.3, 2.0}, {Loop::kPhi, 0.2, 0.3, 2.0}});
  scale(7, {{Loop::kPsi, 0.15, 0.4, 2.5}});
  return sets;
}

// Bitwise equality, so that NaN (an unsettled step) equals NaN and -0 differs from +0.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const simulation::RolloutMetrics& lane, const simulation::RolloutMetrics& alone,
                 const std::string& what) {
  EXPECT_EQ(lane.steps, alone.steps) << what;
  EXPECT_EQ(lane.diverged, alone.diverged) << what;
  EXPECT_EQ(lane.reason, alone.reason) << what;
  EXPECT_TRUE(same_bits(lane.divergence_time, alone.divergence_time)) << what;
  EXPECT_TRUE(same_bits(lane.flown_time, alone.flown_time)) << what;
  EXPECT_TRUE(same_bits(lane.duration, alone.duration)) << what;
  EXPECT_TRUE(same_bits(lane.effort, alone.effort)) << what << ": effort " << lane.effort << " vs " << alone.effort;
  EXPECT_TRUE(same_bits(lane.saturation_fraction, alone.saturation_fraction)) << what;
  for (auto [name, x, y] : {std::tuple{"rotor_rate_rms", lane.rotor_rate_rms, alone.rotor_rate_rms},
                            std::tuple{"max_rotor_step", lane.max_rotor_step, alone.max_rotor_step},
                            std::tuple{"max_abs_phi", lane.max_abs_phi, alone.max_abs_phi},
                            std::tuple{"max_abs_theta", lane.max_abs_theta, alone.max_abs_theta},
                            std::tuple{"tilt_excess", lane.tilt_excess, alone.tilt_excess},
                            std::tuple{"hover_rotor_speed", lane.hover_rotor_speed, alone.hover_rotor_speed},
                            std::tuple{"tilt_limit", lane.tilt_limit, alone.tilt_limit},
                            std::tuple{"thrust rate", lane.rotor_rate_rms_by_axis[0], alone.rotor_rate_rms_by_axis[0]},
                            std::tuple{"roll rate", lane.rotor_rate_rms_by_axis[1], alone.rotor_rate_rms_by_axis[1]},
                            std::tuple{"pitch rate", lane.rotor_rate_rms_by_axis[2], alone.rotor_rate_rms_by_axis[2]},
                            std::tuple{"yaw rate", lane.rotor_rate_rms_by_axis[3], alone.rotor_rate_rms_by_axis[3]}}) {
    EXPECT_TRUE(same_bits(x, y)) << what << " " << name << ": " << x << " vs " << y;
  }
  for (int c = 0; c < simulation::kChannelCount; ++c) {
    const simulation::ChannelMetrics& a = lane.channels[c];
    const simulation::ChannelMetrics& b = alone.channels[c];
    const std::string ch = what + " channel " + simulation::kChannelNames[c];
    EXPECT_EQ(a.tracked, b.tracked) << ch;
    EXPECT_EQ(a.step_count, b.step_count) << ch;
    EXPECT_EQ(a.settled, b.settled) << ch;
    for (auto [name, x, y] :
         {std::tuple{"iae", a.iae, b.iae}, std::tuple{"ise", a.ise, b.ise}, std::tuple{"itae", a.itae, b.itae},
          std::tuple{"itse", a.itse, b.itse}, std::tuple{"max_abs_error", a.max_abs_error, b.max_abs_error},
          std::tuple{"rms_error", a.rms_error, b.rms_error},
          std::tuple{"overshoot", a.overshoot_percent, b.overshoot_percent},
          std::tuple{"rise_time", a.rise_time, b.rise_time},
          std::tuple{"settling_time", a.settling_time, b.settling_time}}) {
      EXPECT_TRUE(same_bits(x, y)) << ch << " " << name << ": " << x << " vs " << y;
    }
  }
  for (int i = 0; i < plant::kStateSize; ++i) {
    EXPECT_TRUE(same_bits(lane.final_state[i], alone.final_state[i]))
        << what << " final " << plant::kStateNames[i] << ": " << lane.final_state[i] << " vs " << alone.final_state[i];
  }
}

struct Coverage {
  int flights = 0, diverged = 0, held = 0;
  int tilted = 0;  // flights with attitude beyond the tilt limit (tilt_excess > 0)
};

void expect_lanes_equal_scalar(const simulation::PreparedScenario& p, const std::vector<LadrcGainSet>& sets,
                               Coverage& coverage, const std::string& what) {
  std::vector<control::LadrcCascade<double>> cascades;
  for (const LadrcGainSet& g : sets) cascades.push_back(make_ladrc_cascade(p.nominal, g));
  std::vector<simulation::RolloutMetrics> lanes(cascades.size());
  simulation::fly_lanes(p, cascades, lanes);
  const CostSpec cost;
  CostSpec smooth;  // the optional terms too
  smooth.smoothness_weight = 3.0;
  smooth.tilt_weight = 5.0;
  for (std::size_t i = 0; i < cascades.size(); ++i) {
    const simulation::RolloutMetrics alone = simulation::fly(p, cascades[i]);
    const std::string lane = what + " lane " + std::to_string(i);
    expect_same(lanes[i], alone, lane);
    EXPECT_TRUE(same_bits(rollout_cost(cost, lanes[i]), rollout_cost(cost, alone))) << lane;
    EXPECT_TRUE(same_bits(rollout_cost(smooth, lanes[i]), rollout_cost(smooth, alone))) << lane;
    ++coverage.flights;
    (alone.diverged ? coverage.diverged : coverage.held) += 1;
    coverage.tilted += alone.tilt_excess > 0.0 ? 1 : 0;
  }
}

TEST(BatchedRollout, LanesEqualScalarRolloutsOnEveryShippedScenario) {
  const std::vector<LadrcGainSet> sets = gain_sets();
  Coverage coverage;
  std::vector<double> divergence_times;
  for (const char* name : kScenarios) {
    for (bool processor : {false, true}) {
      const simulation::PreparedScenario p = prepared(name, processor);
      expect_lanes_equal_scalar(p, sets, coverage, std::string(name) + (processor ? " +TDC" : ""));
      for (const LadrcGainSet& g : sets) {
        const simulation::RolloutMetrics m = simulation::fly(p, make_ladrc_cascade(p.nominal, g));
        if (m.diverged) divergence_times.push_back(m.divergence_time);
      }
    }
  }
  // The comparison must have covered both outcomes, and lanes dying at different periods.
  EXPECT_GT(coverage.held, coverage.flights / 4);
  EXPECT_GT(coverage.diverged, coverage.flights / 8);
  EXPECT_GT(coverage.tilted, coverage.flights / 8);
  std::sort(divergence_times.begin(), divergence_times.end());
  EXPECT_GT(std::unique(divergence_times.begin(), divergence_times.end()) - divergence_times.begin(), 5);
}

// The plant keys of docs/model.md's "Motors and delay", one feature at a time and together.
struct Realism {
  const char* name;
  double motor_time_constant, rotor_accel_max;
  int measurement_delay;
  double rotor_speed_min;
};
constexpr Realism kRealism[] = {{"motor lag", 0.03, 0.0, 0, 0.0},
                                {"lag with acceleration limit", 0.03, 3000.0, 0, 0.0},
                                {"measurement delay", 0.0, 0.0, 2, 0.0},
                                {"idle", 0.0, 0.0, 0, 300.0},
                                {"all together", 0.02, 4000.0, 1, 300.0}};

simulation::PreparedScenario prepared_with(const std::string& name, bool fault_processor, const Realism& r) {
  config::LoadedScenario loaded = config::load_scenario(testing::source_path("configs/scenarios/" + name + ".json"));
  loaded.scenario.fault_processor.enabled = fault_processor;
  loaded.plant.motor_time_constant = r.motor_time_constant;
  loaded.plant.rotor_accel_max = r.rotor_accel_max;
  loaded.plant.measurement_delay = r.measurement_delay;
  loaded.plant.rotor_speed_min = r.rotor_speed_min;
  return simulation::prepare_scenario(loaded.scenario, loaded.plant);
}

TEST(BatchedRollout, LanesEqualScalarRolloutsWithMotorLagDelayAndIdleEachAndTogether) {
  const std::vector<LadrcGainSet> sets = gain_sets();
  for (const Realism& r : kRealism) {
    Coverage coverage;
    for (const char* name : {"paper_disturbance", "paper_rotor_fault", "paper_ellipse_fault", "paper_mass_plus30"}) {
      for (bool processor : {false, true}) {
        expect_lanes_equal_scalar(prepared_with(name, processor, r), sets, coverage,
                                  std::string(r.name) + ", " + name + (processor ? " +TDC" : ""));
      }
    }
    // Both outcomes, so that dying lanes (and their shadows' rotor and delay state) are covered.
    EXPECT_GT(coverage.held, 0) << r.name;
    EXPECT_GT(coverage.diverged, 0) << r.name;
  }
}

TEST(BatchedRollout, PartlyFilledGroupEqualsScalarRollouts) {
  std::vector<LadrcGainSet> sets = gain_sets();
  sets.resize(3);  // lanes 3..7 pad
  Coverage coverage;
  expect_lanes_equal_scalar(prepared("paper_rotor_fault", true), sets, coverage, "rotor fault, 3 lanes");
  sets.resize(1);
  expect_lanes_equal_scalar(prepared("paper_ellipse_fault", false), sets, coverage, "ellipse fault, 1 lane");
}

TEST(BatchedRollout, FlightStopsWhenEveryLaneHasDiverged) {
  std::vector<LadrcGainSet> sets = gain_sets();
  for (LadrcGainSet& g : sets) {
    for (Loop l : {Loop::kTheta, Loop::kPhi}) {
      g[loop_index(l)].b0 *= 0.1;
      g[loop_index(l)].w0 *= 0.3;
      g[loop_index(l)].wc *= 1.5;
    }
  }
  const simulation::PreparedScenario p = prepared("paper_hover_noise", false);
  Coverage coverage;
  expect_lanes_equal_scalar(p, sets, coverage, "all diverge");
  EXPECT_EQ(coverage.diverged, simulation::kRolloutLanes);
  std::vector<control::LadrcCascade<double>> cascades;
  for (const LadrcGainSet& g : sets) cascades.push_back(make_ladrc_cascade(p.nominal, g));
  std::vector<simulation::RolloutMetrics> out(cascades.size());
  simulation::fly_lanes(p, cascades, out);
  for (const simulation::RolloutMetrics& m : out) EXPECT_LT(m.steps, p.steps / 4);
}

TEST(BatchedRollout, OverflowingGainsFlyTheSameInLanesAsInTheScalarLoop) {
  // wc = 1e200 on an angle loop (wc^2 overflows) and b0 = 1e-300 on a position loop: the
  // commands these produce meet the non-finite-command rule of divergence_check.hpp, which
  // lanes and scalar loop must apply alike.
  std::vector<LadrcGainSet> sets = gain_sets();
  sets[2][loop_index(Loop::kTheta)].wc = 1e200;
  sets[5][loop_index(Loop::kPsi)].wc = 1e200;
  sets[6][loop_index(Loop::kX)].b0 = 1e-300;
  Coverage coverage;
  expect_lanes_equal_scalar(prepared("paper_hover_noise", false), sets, coverage, "overflowing gains");
  EXPECT_GE(coverage.diverged, 2);
}

TEST(BatchedRollout, EulerObserverIsLeftToTheScalarPath) {
  const simulation::PreparedScenario p = prepared("paper_hover_noise", false);
  const LadrcGainSet g = config::hand_picked_gains().ladrc;
  EXPECT_TRUE(simulation::lanes_support(p, make_ladrc_cascade(p.nominal, g)));
  EXPECT_FALSE(simulation::lanes_support(p, make_ladrc_cascade(p.nominal, g, control::EsoDiscretisation::kEuler)));
  // lane_group_costs falls back to fly() and gives fly()'s costs.
  const LadrcGainSet* group[4] = {&g, &g, &g, &g};
  double costs[4];
  objectives::lane_group_costs(p, group, control::EsoDiscretisation::kEuler, CostSpec{}, costs);
  const double alone = rollout_cost(
      CostSpec{}, simulation::fly(p, make_ladrc_cascade(p.nominal, g, control::EsoDiscretisation::kEuler)));
  for (double c : costs) EXPECT_TRUE(same_bits(c, alone));
}

// The tuner's batch: groups of eight, a short last group flown one by one, candidates that
// break a constraint skipped -- every cost equals the candidate's cost flown alone, on one
// thread or two.
TEST(BatchedRollout, StageBatchCostsEqualSingleCostsWhateverTheGrouping) {
  std::vector<StageScenario> scenarios;
  for (const char* name : {"paper_rotor_fault", "paper_attitude_steps"}) {
    scenarios.push_back({name, prepared(name, std::string(name) == "paper_rotor_fault"), 1.0});
  }
  std::vector<TunedGain> tuned;
  for (Loop l : {Loop::kVx, Loop::kTheta}) {
    for (int f = 0; f < 3; ++f) tuned.push_back({l, static_cast<GainField>(f)});
  }
  StageConstraints constraints;
  constraints.w0_over_wc_min = 1.0;
  auto stage = [&](int threads) {
    return StageObjective(plant::QuadrotorParams{}, config::hand_picked_gains().ladrc, tuned, scenarios, CostSpec{},
                          EnsembleSpec{}, constraints, control::EsoDiscretisation::kZeroOrderHold, threads);
  };
  const StageObjective one = stage(1), two = stage(2);
  const std::vector<double> centre = one.point_of(config::hand_picked_gains().ladrc);
  const int n = 19;  // 17 flown (two full groups, one short), 2 broken constraints
  Eigen::MatrixXd points(static_cast<Eigen::Index>(centre.size()), n);
  for (int j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < centre.size(); ++i) {
      points(static_cast<Eigen::Index>(i), j) = centre[i] * (0.4 + 0.15 * ((j * 5 + static_cast<int>(i) * 3) % 13));
    }
  }
  points(1, 4) = 0.1 * points(2, 4);    // vx: w0 < wc
  points(4, 11) = 0.1 * points(5, 11);  // theta: w0 < wc
  std::vector<double> a(n), b(n);
  one.evaluate(points, a);
  two.evaluate(points, b);
  int diverged = 0;
  for (int j = 0; j < n; ++j) {
    const double alone = one.cost(one.gains_at(std::span<const double>(points.col(j).data(), centre.size())));
    EXPECT_TRUE(same_bits(a[j], alone)) << "candidate " << j << ": " << a[j] << " vs " << alone;
    EXPECT_TRUE(same_bits(a[j], b[j])) << "candidate " << j;
    diverged += alone >= CostSpec{}.divergence_penalty ? 1 : 0;
  }
  EXPECT_GE(diverged, 2);  // the two broken constraints at least
  EXPECT_LT(diverged, n);
}

}  // namespace
}  // namespace ladrc::objectives
