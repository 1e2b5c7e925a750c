// control/tuned_cascade.hpp: a cascade configured from a gains.hpp-shaped object is the
// simulator's cascade (objectives/controller_setup.cpp), bit for bit, and bad headers are
// refused without an exception.

#include <gtest/gtest.h>

#include <cmath>

#include "config/gains_file.hpp"
#include "config/scenario_loader.hpp"
#include "control/tuned_cascade.hpp"
#include "objectives/controller_setup.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/prepared_scenario.hpp"
#include "test_support.hpp"

namespace ladrc::control {
namespace {

// The shape of the generated header's kTuned (tuning/tune_outputs.cpp, gains_header), with
// different type names: the helpers must not depend on the header's namespace.
struct HeaderLoopGains {
  int order;
  double b0, w0, wc;
};
struct HeaderAirframe {
  double mass, gravity, arm_length, thrust_coeff, torque_coeff, inertia_x, inertia_y, inertia_z, rotor_speed_max;
};
struct HeaderTuned {
  double sample_time;
  bool euler_observer;
  HeaderAirframe airframe;
  HeaderLoopGains loops[kLoopCount];
};

HeaderTuned header_for(const plant::QuadrotorParams& p, const objectives::LadrcGainSet& gains, bool euler = false) {
  HeaderTuned t{p.sample_time,
                euler,
                {p.mass, p.gravity, p.arm_length, p.thrust_coeff, p.torque_coeff, p.inertia_x, p.inertia_y, p.inertia_z,
                 p.max_rotor_speed()},
                {}};
  for (const Loop l : kAllLoops) {
    const LadrcGains<double>& g = gains[loop_index(l)];
    t.loops[loop_index(l)] = {loop_order(l), g.b0, g.w0, g.wc};
  }
  return t;
}

void expect_same_config(const CascadeConfig<double>& a, const CascadeConfig<double>& b) {
  for (int i = 0; i < kLoopCount; ++i) {
    EXPECT_EQ(a.gains[i].b0, b.gains[i].b0) << loop_name(kAllLoops[i]);
    EXPECT_EQ(a.gains[i].w0, b.gains[i].w0) << loop_name(kAllLoops[i]);
    EXPECT_EQ(a.gains[i].wc, b.gains[i].wc) << loop_name(kAllLoops[i]);
  }
  EXPECT_EQ(a.sample_time, b.sample_time);
  EXPECT_EQ(a.hover_thrust, b.hover_thrust);
  EXPECT_EQ(a.discretisation, b.discretisation);
  EXPECT_EQ(a.limits.horizontal_speed_max, b.limits.horizontal_speed_max);
  EXPECT_EQ(a.limits.vertical_speed_max, b.limits.vertical_speed_max);
  EXPECT_EQ(a.limits.tilt_max, b.limits.tilt_max);
  EXPECT_EQ(a.limits.thrust_max, b.limits.thrust_max);
  EXPECT_EQ(a.limits.roll_torque_max, b.limits.roll_torque_max);
  EXPECT_EQ(a.limits.pitch_torque_max, b.limits.pitch_torque_max);
  EXPECT_EQ(a.limits.yaw_torque_max, b.limits.yaw_torque_max);
}

TEST(RuntimeTunedCascade, ConfigFromHeaderEqualsTheSimulatorsConfig) {
  plant::QuadrotorParams p;
  p.mass = 2.1;  // off Table 1, so a field the helper ignored would show
  p.rotor_speed_max = 1000.0;
  const auto& gains = config::hand_picked_gains().ladrc;
  for (const bool euler : {false, true}) {
    const auto simulator =
        objectives::make_ladrc_cascade(p, gains, euler ? EsoDiscretisation::kEuler : EsoDiscretisation::kZeroOrderHold);
    const auto from_header = tuned_cascade_config<double>(header_for(p, gains, euler));
    ASSERT_TRUE(from_header.has_value());
    expect_same_config(*from_header, simulator.config());
  }
}

TEST(RuntimeTunedCascade, CascadeFromHeaderFliesTheHoverExactlyLikeTheSimulator) {
  const config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_hover_noise.json"));
  const simulation::PreparedScenario prepared = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  const auto& gains = config::hand_picked_gains().ladrc;
  const auto simulator = objectives::make_ladrc_cascade(loaded.plant, gains);
  LadrcCascade<double> from_header;
  ASSERT_TRUE(configure_tuned(from_header, header_for(loaded.plant, gains)));
  const simulation::RolloutMetrics a = simulation::fly(prepared, simulator);
  const simulation::RolloutMetrics b = simulation::fly(prepared, from_header);
  ASSERT_EQ(a.steps, b.steps);
  for (int c = 0; c < simulation::kChannelCount; ++c) {
    EXPECT_EQ(a.channels[c].itae, b.channels[c].itae) << c;
    EXPECT_EQ(a.channels[c].max_abs_error, b.channels[c].max_abs_error) << c;
  }
  EXPECT_EQ(a.effort, b.effort);
}

TEST(RuntimeTunedCascade, FaultProcessorAndMixerFromHeaderEqualTheSimulators) {
  const config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_rotor_fault.json"));
  simulation::PreparedScenario prepared = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  simulation::FaultProcessorSpec spec;
  spec.enabled = true;
  simulation::set_fault_processor(prepared, spec);
  const HeaderTuned tuned = header_for(loaded.plant, config::hand_picked_gains().ladrc);
  const auto c = tuned_fault_processor_config<double>(tuned);
  ASSERT_TRUE(c.has_value());
  const FaultProcessorConfig<double>& s = prepared.fault_processor.config();
  for (const auto& [mine, theirs] : {std::pair{c->sample_time, s.sample_time},
                                     {c->mass, s.mass},
                                     {c->gravity, s.gravity},
                                     {c->inertia_x, s.inertia_x},
                                     {c->inertia_y, s.inertia_y},
                                     {c->inertia_z, s.inertia_z},
                                     {c->filter_tau, s.filter_tau},
                                     {c->limits.thrust_max, s.limits.thrust_max},
                                     {c->limits.yaw_torque_max, s.limits.yaw_torque_max}}) {
    EXPECT_EQ(mine, theirs);
  }
  const MixerGeometry<double> m = tuned_mixer<double>(tuned);
  EXPECT_EQ(m.thrust_coeff, prepared.mixer.thrust_coeff);
  EXPECT_EQ(m.torque_coeff, prepared.mixer.torque_coeff);
  EXPECT_EQ(m.arm_length, prepared.mixer.arm_length);
  EXPECT_EQ(m.rotor_speed_max, prepared.mixer.rotor_speed_max);
}

TEST(RuntimeTunedCascade, AnotherSampleTimeRebuildsTheObserversAtThatRate) {
  const plant::QuadrotorParams p;
  const HeaderTuned tuned = header_for(p, config::hand_picked_gains().ladrc);
  LadrcCascade<float> cascade;
  ASSERT_TRUE(configure_tuned(cascade, tuned, 0.005f));
  EXPECT_EQ(cascade.config().sample_time, 0.005f);
  // theta's observer: beta = exp(-w0 Ts) at the new Ts, first gain 1 - beta^3 (control/eso.hpp).
  const float w0 = float(tuned.loops[loop_index(Loop::kTheta)].w0);
  const float beta = std::exp(-w0 * 0.005f);
  EXPECT_NEAR(cascade.loop2(Loop::kTheta).observer().correction_gains()[0], 1.0f - beta * beta * beta, 1e-6f);
}

TEST(RuntimeTunedCascade, RefusesAWrongOrderABadAirframeOrSampleTimeAndKeepsTheOldConfig) {
  const plant::QuadrotorParams p;
  const HeaderTuned good = header_for(p, config::hand_picked_gains().ladrc);
  LadrcCascade<double> cascade;
  ASSERT_TRUE(configure_tuned(cascade, good));

  HeaderTuned swapped = good;  // a header whose loops are not in Loop order
  std::swap(swapped.loops[loop_index(Loop::kX)], swapped.loops[loop_index(Loop::kTheta)]);
  EXPECT_FALSE(tuned_cascade_config<double>(swapped).has_value());
  HeaderTuned no_mass = good;
  no_mass.airframe.mass = 0.0;
  EXPECT_FALSE(tuned_cascade_config<double>(no_mass).has_value());
  EXPECT_FALSE(tuned_fault_processor_config<double>(no_mass).has_value());
  HeaderTuned bad_gain = good;
  bad_gain.loops[loop_index(Loop::kVz)].w0 = std::nan("");
  EXPECT_FALSE(configure_tuned(cascade, bad_gain));
  EXPECT_FALSE(tuned_cascade_config<double>(good, 0.0).has_value());
  EXPECT_FALSE(tuned_cascade_config<double>(good, -0.01).has_value());

  // The refused configurations left the good one in place.
  EXPECT_TRUE(cascade.configured());
  EXPECT_EQ(cascade.config().gains[loop_index(Loop::kVz)].w0, good.loops[loop_index(Loop::kVz)].w0);
}

}  // namespace
}  // namespace ladrc::control
