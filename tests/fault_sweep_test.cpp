// The fault sweep (simulation/fault_sweep.hpp): the grid, the largest loss flown, and a result that
// does not depend on the number of threads.

#include "simulation/fault_sweep.hpp"

#include <gtest/gtest.h>

#include "config/gains_file.hpp"
#include "objectives/controller_setup.hpp"
#include "simulation/closed_loop.hpp"
#include "test_support.hpp"

namespace ladrc::app {
namespace {

const plant::QuadrotorParams kNominal;

simulation::Scenario short_hover() {
  simulation::Scenario s;
  s.name = "sweep_hover";
  s.duration = 6.0;
  s.initial_state[plant::kZ] = 1.0;
  s.references[static_cast<int>(simulation::Channel::kZ)].initial = 1.0;
  s.noise.level = 0.05;  // the noise realisation is shared by every cell
  return s;
}

simulation::SweepFlight ladrc_flight() {
  const auto cascade = objectives::make_ladrc_cascade(kNominal, config::hand_picked_gains().ladrc);
  return [cascade](const simulation::PreparedScenario& p, simulation::PositionErrorRecorder& r) {
    return simulation::fly(p, cascade, r);
  };
}

TEST(FaultSweep, GridEndsExactlyAtTheLargestLoss) {
  simulation::FaultSweepOptions o;
  o.loss_step = 0.2;
  o.loss_max = 0.6;
  o.fault_time = 1.0;
  const simulation::FaultSweepResult r = simulation::run_fault_sweep(short_hover(), kNominal, ladrc_flight(), o);
  ASSERT_EQ(r.losses.size(), 4u);
  EXPECT_DOUBLE_EQ(r.losses.back(), 0.6);
  EXPECT_EQ(r.cells.size(), 4u * 4u * 2u);
  for (int rotor = 1; rotor <= 4; ++rotor) {
    for (int l = 0; l < 4; ++l) {
      for (const bool p : {false, true}) {
        EXPECT_EQ(r.cell(rotor, l, p).rotor, rotor);
        EXPECT_EQ(r.cell(rotor, l, p).processor, p);
        EXPECT_DOUBLE_EQ(r.cell(rotor, l, p).loss, r.losses[l]);
      }
    }
    // 0 % is a healthy flight; 60 % cannot be hovered with yaw held (rotor 1 would need
    // 1/0.4 of the hover thrust, beyond the 2x limit).
    EXPECT_FALSE(r.cell(rotor, 0, false).metrics.diverged);
    EXPECT_TRUE(r.cell(rotor, 3, false).metrics.diverged);
    for (int p = 0; p < 2; ++p) {
      EXPECT_GE(r.largest_flown[rotor - 1][p], 0.0);
      EXPECT_LT(r.largest_flown[rotor - 1][p], 0.6);
    }
  }
}

TEST(FaultSweep, ResultDoesNotDependOnTheThreadCount) {
  simulation::FaultSweepOptions o;
  o.loss_step = 0.2;
  o.loss_max = 0.6;
  o.fault_time = 1.0;
  o.threads = 1;
  const simulation::FaultSweepResult one = simulation::run_fault_sweep(short_hover(), kNominal, ladrc_flight(), o);
  o.threads = 2;
  const simulation::FaultSweepResult two = simulation::run_fault_sweep(short_hover(), kNominal, ladrc_flight(), o);
  ASSERT_EQ(one.cells.size(), two.cells.size());
  for (std::size_t i = 0; i < one.cells.size(); ++i) {
    const auto &a = one.cells[i], &b = two.cells[i];
    EXPECT_EQ(a.metrics.diverged, b.metrics.diverged) << i;
    EXPECT_EQ(a.metrics.effort, b.metrics.effort) << i;
    EXPECT_EQ(a.metrics.steps, b.metrics.steps) << i;
    for (int c = 0; c < simulation::kChannelCount; ++c)
      EXPECT_EQ(a.metrics.channels[c].itae, b.metrics.channels[c].itae) << i;
    EXPECT_EQ(a.recovery.peak, b.recovery.peak) << i;
  }
  EXPECT_EQ(one.largest_flown, two.largest_flown);
}

TEST(FaultSweep, RefusesOptionsNamingTheFlag) {
  simulation::FaultSweepOptions o;
  o.loss_step = 0.0;
  o.fault_time = 99.0;
  testing::expect_messages_name(simulation::validate_fault_sweep(o, short_hover()), {"--sweep-step", "--fault-time"});
  EXPECT_THROW(simulation::run_fault_sweep(short_hover(), kNominal, ladrc_flight(), o), std::invalid_argument);
}

}  // namespace
}  // namespace ladrc::app
