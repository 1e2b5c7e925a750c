// The tuner's batch objective: gains mapping, constraint penalties, and a batch that gives
// the same costs as flying each candidate alone, on any thread count.

#include "objectives/stage_objective.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "config/gains_file.hpp"
#include "stage_test_support.hpp"

namespace ladrc::objectives {
namespace {

using control::Loop;

// psi's three gains and theta's wc over two flights.
StageObjective make_stage(int threads, StageConstraints constraints = {}) {
  std::vector<TunedGain> tuned = testing::yaw_gains();
  tuned.push_back({Loop::kTheta, GainField::kWc});
  return testing::stage_over({"paper_mass_plus30", "paper_attitude_steps"}, std::move(tuned), constraints, threads);
}

TEST(StageObjective, PointMapsOntoTheTunedGainsOnly) {
  const StageObjective stage = make_stage(1);
  const std::vector<double> x{50.0, 20.0, 5.0, 12.0};
  const LadrcGainSet g = stage.gains_at(x);
  EXPECT_EQ(g[control::loop_index(Loop::kPsi)].b0, 50.0);
  EXPECT_EQ(g[control::loop_index(Loop::kPsi)].w0, 20.0);
  EXPECT_EQ(g[control::loop_index(Loop::kPsi)].wc, 5.0);
  EXPECT_EQ(g[control::loop_index(Loop::kTheta)].wc, 12.0);
  EXPECT_EQ(g[control::loop_index(Loop::kTheta)].w0,
            config::hand_picked_gains().ladrc[control::loop_index(Loop::kTheta)].w0);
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

TEST(StageObjective, PairsFlownInAnySplitAggregateToTheBatchCostsBitForBit) {
  // What the MPI evaluator relies on: pairs flown in pieces (by different ranks) and
  // aggregated give evaluate()'s costs exactly, also for a candidate that breaks a constraint.
  StageConstraints constraints;
  constraints.w0_over_wc_min = 2.0;
  const StageObjective stage = make_stage(2, constraints);
  Eigen::MatrixXd points(4, 3);
  points << 60.3, 40.0, 60.3, 18.0, 10.0, 10.0, 6.0, 3.0, 10.0, 15.0, 10.0, 15.0;  // column 2: w0 < 2 wc
  std::vector<double> whole(3);
  stage.evaluate(points, whole);
  ASSERT_EQ(stage.scenarios().size(), 2u);
  std::vector<double> pairs(6, -1.0);
  for (auto [first, last] : {std::pair<std::size_t, std::size_t>{3, 6}, {0, 1}, {1, 3}, {2, 2}}) {
    stage.fly_pairs(points, first, last, std::span<double>(pairs).subspan(first, last - first));
  }
  EXPECT_EQ(pairs[4], 0.0);  // not flown
  EXPECT_EQ(pairs[5], 0.0);
  std::vector<double> pieces(3);
  stage.aggregate(points, pairs, pieces);
  for (int j = 0; j < 3; ++j)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(pieces[j]), std::bit_cast<std::uint64_t>(whole[j])) << j;
  EXPECT_GT(whole[2], CostSpec{}.divergence_penalty);
}

TEST(StageObjective, FlyPairsRefusesARangeOutsideTheBatch) {
  const StageObjective stage = make_stage(1);
  Eigen::MatrixXd points = Eigen::MatrixXd::Constant(4, 1, 10.0);
  std::vector<double> out(3);
  EXPECT_THROW(stage.fly_pairs(points, 0, 3, out), std::invalid_argument);  // 1 point x 2 scenarios
  EXPECT_THROW(stage.fly_pairs(points, 2, 1, out), std::invalid_argument);
  std::vector<double> costs(1);
  EXPECT_THROW(stage.aggregate(points, std::vector<double>(3), costs), std::invalid_argument);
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
