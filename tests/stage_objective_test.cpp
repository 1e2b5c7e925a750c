// The tuner's batch objective: gains mapping, constraint penalties, and a batch that gives
// the same costs as flying each candidate alone, on any thread count.

#include "objectives/stage_objective.hpp"

#include <gtest/gtest.h>

#include "app/gains_file.hpp"
#include "app/scenario_loader.hpp"
#include "test_support.hpp"

namespace ladrc::objectives {
namespace {

using control::Loop;

StageObjective make_stage(int threads, StageConstraints constraints = {}) {
  std::vector<StageScenario> scenarios;
  for (const char* name : {"paper_mass_plus30", "paper_attitude_steps"}) {
    const auto loaded = app::load_scenario(testing::source_path(std::string("configs/scenarios/") + name + ".json"));
    scenarios.push_back({name, prepare_scenario(loaded.scenario, loaded.plant), 1.0});
  }
  std::vector<TunedGain> tuned;
  for (int f = 0; f < 3; ++f) tuned.push_back({Loop::kPsi, static_cast<GainField>(f)});
  tuned.push_back({Loop::kTheta, GainField::kWc});
  return StageObjective(plant::QuadrotorParams{}, app::hand_picked_gains().ladrc, tuned, std::move(scenarios), CostSpec{},
                        EnsembleSpec{}, constraints, control::EsoDiscretisation::kZeroOrderHold, threads);
}

TEST(StageObjective, PointMapsOntoTheTunedGainsOnly) {
  const StageObjective stage = make_stage(1);
  const std::vector<double> x{50.0, 20.0, 5.0, 12.0};
  const LadrcGainSet g = stage.gains_at(x);
  EXPECT_EQ(g[control::loop_index(Loop::kPsi)].b0, 50.0);
  EXPECT_EQ(g[control::loop_index(Loop::kPsi)].w0, 20.0);
  EXPECT_EQ(g[control::loop_index(Loop::kPsi)].wc, 5.0);
  EXPECT_EQ(g[control::loop_index(Loop::kTheta)].wc, 12.0);
  EXPECT_EQ(g[control::loop_index(Loop::kTheta)].w0, app::hand_picked_gains().ladrc[control::loop_index(Loop::kTheta)].w0);
  EXPECT_EQ(stage.point_of(g), x);
}

TEST(StageObjective, BatchCostsEqualSingleCostsOnAnyThreadCount) {
  const StageObjective one = make_stage(1), two = make_stage(2);
  Eigen::MatrixXd points(4, 3);
  points << 60.3, 40.0, 80.0, 18.0, 10.0, 40.0, 6.0, 3.0, 12.0, 15.0, 10.0, 25.0;
  std::vector<double> a(3), b(3);
  one.evaluate(points, a);
  two.evaluate(points, b);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(a[j], b[j]);
    EXPECT_EQ(a[j], one.cost(one.gains_at(std::span<const double>(points.col(j).data(), 4))));
  }
}

TEST(StageObjective, BrokenConstraintCostsMoreThanAnyDivergenceWithoutFlying) {
  StageConstraints constraints;
  constraints.w0_over_wc_min = 2.0;
  const StageObjective stage = make_stage(1, constraints);
  // psi: w0 = 10 < 2 * wc = 20.
  const LadrcGainSet bad = stage.gains_at(std::vector<double>{60.3, 10.0, 10.0, 15.0});
  EXPECT_DOUBLE_EQ(stage.constraint_violation(bad), 0.5);
  EXPECT_DOUBLE_EQ(stage.cost(bad), CostSpec{}.divergence_penalty * 2.5);
  const LadrcGainSet good = stage.gains_at(std::vector<double>{60.3, 30.0, 10.0, 15.0});
  EXPECT_EQ(stage.constraint_violation(good), 0.0);
  EXPECT_LT(stage.cost(good), CostSpec{}.divergence_penalty);
}

TEST(StageObjective, InnerLoopMustBeFasterThanItsOuterLoop) {
  StageConstraints constraints;
  constraints.inner_over_outer_min = 3.0;
  const StageObjective stage = make_stage(1, constraints);
  // theta (inner of vx) at wc 12 against vx's hand-picked wc 4: 12 >= 3 * 4 holds.
  EXPECT_EQ(stage.constraint_violation(stage.gains_at(std::vector<double>{60.3, 18.0, 6.0, 12.0})), 0.0);
  // wc 6 < 12 breaks it by half.
  EXPECT_DOUBLE_EQ(stage.constraint_violation(stage.gains_at(std::vector<double>{60.3, 18.0, 6.0, 6.0})), 0.5);
}

}  // namespace
}  // namespace ladrc::objectives
