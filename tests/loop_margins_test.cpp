// Loop margins (objectives/loop_margins.hpp, docs/model.md "Loop margins"): against a loop
// computed by hand, against the runtime's own loop, and the properties the definitions imply.

#include "objectives/loop_margins.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "control/ladrc.hpp"

namespace ladrc::objectives {
namespace {

constexpr double kPi = std::numbers::pi;

// u = k (r - y) on y' = b u held over Ts: L(z) = a / (z - 1) with a = k b Ts. By hand: the
// closed-loop pole is 1 - a; L(-1) = -a/2, so the gain margin is 2/a; |L(e^jt)| = a / (2 sin(t/2))
// is 1 at t_c = 2 asin(a/2), where arg L = -(pi/2 + t_c/2), so the phase margin is
// pi/2 - asin(a/2); |T(e^jt)|^2 = a^2 / (1 - 2 (1-a) cos t + (1-a)^2) halves its DC value 1 at
// cos t = (1 + (1-a)^2 - 2 a^2) / (2 (1-a)).
SampledLoop proportional_integrator_loop(double k, double b, double ts) {
  SampledLoop loop;
  loop.sample_time = ts;
  loop.plant = {Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Constant(1, 1, b * ts),
                Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  loop.controller = {Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 2), Eigen::MatrixXd(1, 0), Eigen::MatrixXd(1, 2)};
  loop.controller.d << -k, k;
  return loop;
}

TEST(LoopMargins, ProportionalControlOfASampledIntegratorHasTheHandComputedMargins) {
  const double k = 2.0, b = 1.0, ts = 0.1, a = k * b * ts;
  const LoopMargins m = margins_of(proportional_integrator_loop(k, b, ts));
  ASSERT_TRUE(m.stable);
  ASSERT_TRUE(m.gain_margin_upper_db && m.phase_margin_deg && m.crossover_rad_s && m.delay_margin_s &&
              m.bandwidth_rad_s);
  EXPECT_NEAR(*m.gain_margin_upper_db, 20.0 * std::log10(2.0 / a), 1e-9);
  EXPECT_FALSE(m.gain_margin_lower_db);  // no crossing below k = 1: L never reaches -1 from inside
  const double crossover = 2.0 * std::asin(a / 2.0) / ts;
  const double phase_margin = kPi / 2.0 - std::asin(a / 2.0);
  EXPECT_NEAR(*m.crossover_rad_s, crossover, 1e-9);
  EXPECT_NEAR(*m.phase_margin_deg, phase_margin * 180.0 / kPi, 1e-7);
  EXPECT_NEAR(*m.delay_margin_s, phase_margin / crossover, 1e-9);
  const double half_power = std::acos((1.0 + (1.0 - a) * (1.0 - a) - 2.0 * a * a) / (2.0 * (1.0 - a))) / ts;
  EXPECT_NEAR(*m.bandwidth_rad_s, half_power, 1e-9);
}

TEST(LoopMargins, ALoopPastItsGainMarginIsUnstableAndHasNoMargins) {
  const LoopMargins m = margins_of(proportional_integrator_loop(25.0, 1.0, 0.1));  // pole at 1 - 2.5
  EXPECT_FALSE(m.stable);
  EXPECT_FALSE(m.phase_margin_deg);
  EXPECT_FALSE(m.gain_margin_upper_db);
}

// The identified state space and the runtime's step(), each joined to the same sampled plant,
// fly the same flight: the margins describe the code that flies.
template <int Order>
void expect_identified_loop_flies_like_the_runtime(const LadrcLoopUnderTest& spec) {
  const std::optional<SampledLoop> loop = sampled_ladrc_loop(spec);
  ASSERT_TRUE(loop);
  control::Ladrc<double, Order> law;
  const double inf = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(law.configure(spec.gains, spec.sample_time, -inf, inf, spec.discretisation));
  auto s = law.initial_state(0.0, 0.0, 0.0);
  const auto& p = loop->plant;
  const auto& c = loop->controller;
  Eigen::VectorXd xp = Eigen::VectorXd::Zero(p.a.rows()), xc = Eigen::VectorXd::Zero(c.a.rows());
  Eigen::VectorXd xp_runtime = xp;
  for (int k = 0; k < 400; ++k) {
    const double r = k < 200 ? 1.0 : -0.5;
    const double y = (p.c * xp)(0, 0), y_runtime = (p.c * xp_runtime)(0, 0);
    const double u = (c.c * xc)(0, 0) + c.d(0, 0) * y + c.d(0, 1) * r;
    xc = c.a * xc + c.b.col(0) * y + c.b.col(1) * r;
    const double u_runtime = law.step(s, y_runtime, r);
    ASSERT_NEAR(u, u_runtime, 1e-9 * (1.0 + std::abs(u_runtime))) << "period " << k;
    xp = p.a * xp + p.b * u;
    xp_runtime = p.a * xp_runtime + p.b * u_runtime;
  }
}

TEST(LoopMargins, IdentifiedLadrcLoopFliesLikeTheRuntimesStep) {
  expect_identified_loop_flies_like_the_runtime<1>({1, 9.81, {9.81, 12.0, 3.0}, 0.01});
  expect_identified_loop_flies_like_the_runtime<2>({2, 1.0 / 0.0478, {1.0 / 0.05, 60.0, 15.0}, 0.01});
  expect_identified_loop_flies_like_the_runtime<2>(
      {2, 1.0 / 0.0478, {1.0 / 0.05, 60.0, 15.0}, 0.01, control::EsoDiscretisation::kEuler});
  expect_identified_loop_flies_like_the_runtime<1>({1, 1.0, {1.0, 4.0, 1.0}, 0.01, {}, 2});
}

TEST(LoopMargins, FirstOrderLadrcWithAFastObserverHasTheBandwidthItsWcAsksFor) {
  // With b0 = b and w0 >> wc the loop is y/r = wc / (s + wc): bandwidth wc.
  const std::optional<SampledLoop> loop = sampled_ladrc_loop({1, 2.0, {2.0, 40.0, 2.0}, 0.001});
  ASSERT_TRUE(loop);
  const LoopMargins m = margins_of(*loop);
  ASSERT_TRUE(m.stable && m.bandwidth_rad_s);
  EXPECT_NEAR(*m.bandwidth_rad_s, 2.0, 0.1);
}

TEST(LoopMargins, ADelayOfOnePeriodTakesCrossoverTimesTsOffThePhaseMargin) {
  // A delay changes arg L by -w Ts and leaves |L|, and so the crossover, as it was.
  LadrcLoopUnderTest spec{2, 1.0 / 0.0478, {1.0 / 0.0478, 50.0, 12.0}, 0.01};
  const LoopMargins prompt = margins_of(*sampled_ladrc_loop(spec));
  spec.delay = 1;
  const LoopMargins late = margins_of(*sampled_ladrc_loop(spec));
  ASSERT_TRUE(prompt.stable && late.stable && prompt.phase_margin_deg && late.phase_margin_deg);
  EXPECT_NEAR(*late.crossover_rad_s, *prompt.crossover_rad_s, 1e-9);
  EXPECT_NEAR(*prompt.phase_margin_deg - *late.phase_margin_deg, *prompt.crossover_rad_s * 0.01 * 180.0 / kPi, 1e-6);
  EXPECT_LT(*late.gain_margin_upper_db, *prompt.gain_margin_upper_db);
}

// Every loop that flies acts on measurements the airframe's measurement_delay periods old, so
// the margins tune reports for a job (table.md, metrics.json) must be those of the delayed loop.
TEST(LoopMargins, TunedMarginsAreThoseOfTheLoopDelayedByTheAirframesMeasurementDelay) {
  plant::QuadrotorParams prompt, delayed;
  delayed.measurement_delay = 2;
  const int i = control::loop_index(control::Loop::kPsi);
  LadrcGainSet gains{};
  for (control::Loop l : control::kAllLoops) gains[control::loop_index(l)] = {nominal_b0(prompt)[i], 20.0, 5.0};
  const auto zoh = control::EsoDiscretisation::kZeroOrderHold;
  const LoopMargins reported = tuned_loop_margins(delayed, gains, zoh, control::Loop::kPsi);
  const LoopMargins expected =
      margins_of(*sampled_ladrc_loop({2, nominal_b0(delayed)[i], gains[i], delayed.sample_time, zoh, 2}));
  ASSERT_TRUE(reported.stable && reported.phase_margin_deg && expected.phase_margin_deg);
  EXPECT_EQ(*reported.phase_margin_deg, *expected.phase_margin_deg);
  const LoopMargins undelayed = tuned_loop_margins(prompt, gains, zoh, control::Loop::kPsi);
  ASSERT_TRUE(undelayed.phase_margin_deg && undelayed.crossover_rad_s);
  EXPECT_NEAR(*undelayed.phase_margin_deg - *reported.phase_margin_deg,
              *undelayed.crossover_rad_s * 2 * prompt.sample_time * 180.0 / kPi, 1e-6);
}

TEST(LoopMargins, AttitudeLoopIsConditionallyStableWithMarginsOnBothSides) {
  // The observer's integral action on a double integrator: L ~ 1/s^3 at low frequency, so the
  // loop also has a lower gain margin.
  const std::optional<SampledLoop> loop = sampled_ladrc_loop({2, 1.0 / 0.0478, {1.0 / 0.0478, 50.0, 12.0}, 0.01});
  ASSERT_TRUE(loop);
  const LoopMargins m = margins_of(*loop);
  ASSERT_TRUE(m.stable && m.gain_margin_upper_db && m.gain_margin_lower_db && m.phase_margin_deg);
  EXPECT_GT(*m.gain_margin_upper_db, 0.0);
  EXPECT_LT(*m.gain_margin_lower_db, 0.0);
  EXPECT_GT(*m.phase_margin_deg, 0.0);
  EXPECT_LT(*m.phase_margin_deg, 90.0);
}

TEST(LoopMargins, RefusesGainsTheRuntimeRefuses) {
  EXPECT_FALSE(sampled_ladrc_loop({1, 1.0, {1.0, -4.0, 1.0}, 0.01}));
  EXPECT_FALSE(sampled_ladrc_loop({3, 1.0, {1.0, 4.0, 1.0}, 0.01}));
  EXPECT_FALSE(sampled_ladrc_loop({1, 1.0, {1.0, 4.0, 1.0}, 0.01, {}, -1}));
}

}  // namespace
}  // namespace ladrc::objectives
