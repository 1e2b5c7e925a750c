// The runtime in float (what a microcontroller without a double FPU runs) flies like the
// double runtime the tuner scores: same scenarios, same simulator loop, the float cascade
// behind an adapter that rounds the measurements to float and the commands back.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "config/gains_file.hpp"
#include "config/scenario_loader.hpp"
#include "control/ladrc_cascade.hpp"
#include "objectives/controller_setup.hpp"
#include "simulation/closed_loop.hpp"
#include "test_support.hpp"

namespace ladrc::objectives {
namespace {

// fly() measures and commands in double; this presents a LadrcCascade<T> to it.
template <class T>
class ScalarAdapter {
 public:
  using State = typename control::LadrcCascade<T>::State;
  explicit ScalarAdapter(const control::LadrcCascade<T>& cascade) : cascade_(cascade) {}

  State initial_state(const control::Measurement<double>& y) const { return cascade_.initial_state(cast(y)); }

  control::CascadeCommand<double> step(State& s, const control::Measurement<double>& y,
                                       const control::Setpoint<double>& r) const {
    control::Setpoint<T> rt;
    rt.x = T(r.x);
    rt.y = T(r.y);
    rt.z = T(r.z);
    rt.psi = T(r.psi);
    rt.attitude_mode = r.attitude_mode;
    rt.phi = T(r.phi);
    rt.theta = T(r.theta);
    const control::CascadeCommand<T> c = cascade_.step(s, cast(y), rt);
    control::CascadeCommand<double> out;
    for (int i = 0; i < 4; ++i) out.U[i] = c.U[i];
    out.vx_ref = c.vx_ref;
    out.vy_ref = c.vy_ref;
    out.vz_ref = c.vz_ref;
    out.ux = c.ux;
    out.uy = c.uy;
    out.theta_ref = c.theta_ref;
    out.phi_ref = c.phi_ref;
    return out;
  }

 private:
  static control::Measurement<T> cast(const control::Measurement<double>& y) {
    return {T(y.phi), T(y.dphi), T(y.theta), T(y.dtheta), T(y.psi), T(y.dpsi),
            T(y.x),   T(y.dx),   T(y.y),     T(y.dy),     T(y.z),   T(y.dz)};
  }
  const control::LadrcCascade<T>& cascade_;
};

// The same configuration as make_ladrc_cascade builds, rounded to float.
control::LadrcCascade<float> float_cascade(const plant::QuadrotorParams& nominal, const LadrcGainSet& gains) {
  const control::CascadeConfig<double> d = make_ladrc_cascade(nominal, gains).config();
  control::CascadeConfig<float> f;
  for (int i = 0; i < control::kLoopCount; ++i)
    f.gains[i] = {float(d.gains[i].b0), float(d.gains[i].w0), float(d.gains[i].wc)};
  f.limits = control::Airframe<float>::from(nominal.airframe()).limits();
  f.sample_time = float(d.sample_time);
  f.hover_thrust = float(d.hover_thrust);
  control::LadrcCascade<float> cascade;
  EXPECT_TRUE(cascade.configure(f));
  return cascade;
}

// Position (x, y, z) of every period.
struct PositionRecorder {
  std::vector<std::array<double, 3>> positions;
  template <class Record>
  void record(const Record& r) {
    positions.push_back({r.state[plant::kX], r.state[plant::kY], r.state[plant::kZ]});
  }
};

// Sum of ITAE over the channels the scenario tracks.
double total_itae(const simulation::RolloutMetrics& m) {
  double sum = 0.0;
  for (const simulation::ChannelMetrics& c : m.channels) sum += c.tracked ? c.itae : 0.0;
  return sum;
}

struct Comparison {
  simulation::RolloutMetrics as_double, as_float;
  double largest_position_gap = 0.0;  // max over periods of |p_float - p_double| [m]
};

Comparison fly_both(const std::string& scenario_file, const LadrcGainSet& gains) {
  const config::LoadedScenario loaded = config::load_scenario(testing::source_path(scenario_file));
  const simulation::PreparedScenario p = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  const auto d = make_ladrc_cascade(loaded.plant, gains);
  const auto f = float_cascade(loaded.plant, gains);
  PositionRecorder rd, rf;
  rd.positions.reserve(p.steps);
  rf.positions.reserve(p.steps);
  Comparison c;
  c.as_double = simulation::fly(p, d, rd);
  c.as_float = simulation::fly(p, ScalarAdapter<float>(f), rf);
  EXPECT_EQ(rd.positions.size(), rf.positions.size());
  for (std::size_t k = 0; k < std::min(rd.positions.size(), rf.positions.size()); ++k) {
    double gap = 0.0;
    for (int i = 0; i < 3; ++i) gap += std::pow(rd.positions[k][i] - rf.positions[k][i], 2);
    c.largest_position_gap = std::max(c.largest_position_gap, std::sqrt(gap));
  }
  return c;
}

// What the ITAE-only paper job tuned (seed 1; the README's table until the jobs gained a
// saturation penalty): bandwidths up to w0 Ts = 2.1, where the observer's correction gains
// are furthest from 1 and rounding matters most.
LadrcGainSet readme_tuned_gains() {
  LadrcGainSet g{};
  using control::Loop;
  const auto set = [&](Loop l, double b0, double w0, double wc) { g[control::loop_index(l)] = {b0, w0, wc}; };
  set(Loop::kZ, 0.6403, 0.402, 8.987);
  set(Loop::kVz, 0.06625, 26.91, 29.82);
  set(Loop::kX, 0.989, 0.3623, 1.648);
  set(Loop::kVx, 82.49, 18.82, 22.11);
  set(Loop::kTheta, 189.6, 209.6, 99.14);
  set(Loop::kY, 0.8739, 0.4989, 1.416);
  set(Loop::kVy, 11.26, 2.303, 5.08);
  set(Loop::kPhi, 68.49, 48.23, 28.06);
  set(Loop::kPsi, 79.86, 9.498, 31.54);
  return g;
}

TEST(RuntimeFloat, FloatCascadeFliesTheHoverLikeTheDoubleOneWithHandPickedGains) {
  const Comparison c = fly_both("configs/scenarios/paper_hover_noise.json", config::hand_picked_gains().ladrc);
  ASSERT_FALSE(c.as_double.diverged);
  ASSERT_FALSE(c.as_float.diverged);
  // Float rounding (relative 6e-8) in a loop that rejects it. Measured: 1.7e-6 m at worst
  // over the 20 s flight, ITAE 3e-7 apart (relative).
  EXPECT_LT(c.largest_position_gap, 1e-4);
  EXPECT_NEAR(total_itae(c.as_float), total_itae(c.as_double), 1e-5 * total_itae(c.as_double));
}

TEST(RuntimeFloat, FloatCascadeScoresLikeTheDoubleOneWithFastTunedGains) {
  for (const char* scenario :
       {"configs/scenarios/paper_hover_noise.json", "configs/scenarios/paper_attitude_steps.json",
        "configs/scenarios/paper_disturbance.json"}) {
    const Comparison c = fly_both(scenario, readme_tuned_gains());
    ASSERT_FALSE(c.as_double.diverged) << scenario;
    ASSERT_FALSE(c.as_float.diverged) << scenario;
    // Measured: noisy hover 8.5 mm apart at worst (the noise itself is 0.1 m), ITAE 0.65 %
    // apart; attitude steps and disturbance 1e-4 and 3e-7 apart. The noisy hover is the
    // loosest because float position observers near 2 m resolve 2.4e-7 m per step, and
    // high-gain loops (vx b0 = 82) turn that into a different noise response.
    if (std::string(scenario).find("hover") != std::string::npos) {
      EXPECT_LT(c.largest_position_gap, 0.03);
    }
    EXPECT_NEAR(total_itae(c.as_float), total_itae(c.as_double), 0.02 * total_itae(c.as_double)) << scenario;
  }
}

}  // namespace
}  // namespace ladrc::objectives
