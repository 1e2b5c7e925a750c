// PSO: convergence, stop reasons, non-finite costs, option validation and the constriction
// factor (HPSO: optimizer_hpso_test.cpp; the box and the budget: optimizer_registry_test.cpp).

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "optimizer/batch_evaluator.hpp"
#include "optimizer/hpso.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "optimizer/pso.hpp"
#include "optimizer/test_functions.hpp"
#include "optimizer_test_support.hpp"

namespace ladrc::optimizer {
namespace {

using testing::budget_only;

TEST(Pso, ReachesTheSphereOptimumWhenTheTopologyIsARing) {
  for (SwarmTopology topology : {SwarmTopology::kRing, SwarmTopology::kGrowingRing}) {
    const TestProblem sphere(TestFunction::kSphere, 4, 5);
    PsoOptions o;
    o.topology = topology;
    o.inertia = InertiaSchedule::kConstriction;
    o.c1 = o.c2 = 2.05;
    const Summary s = minimize_pso(sphere.make_problem(), o, budget_only(20000), 2);
    EXPECT_LT(s.best_cost, 1e-6) << to_string(topology);
  }
}

TEST(Pso, StopsForTheRightReasonWhenEachCriterionBindsFirst) {
  const Problem sphere = TestProblem(TestFunction::kSphere, 3, 1).make_problem();
  PsoOptions swarm;
  swarm.swarm_size = 20;

  StoppingCriteria iterations;
  iterations.iterations = 7;
  Summary s = minimize_pso(sphere, swarm, iterations, 1);
  EXPECT_EQ(s.stop_reason, StopReason::kMaxIterations);
  EXPECT_EQ(s.iterations, 7u);
  EXPECT_EQ(s.evaluations, 140u);
  EXPECT_EQ(s.history.size(), 7u);

  StoppingCriteria target;
  target.iterations = 1000;
  target.target = 1e-3;
  s = minimize_pso(sphere, swarm, target, 1);
  EXPECT_EQ(s.stop_reason, StopReason::kTargetReached);
  EXPECT_LE(s.best_cost, 1e-3);
  EXPECT_LT(s.iterations, 1000u);

  StoppingCriteria budget = budget_only(333);
  s = minimize_pso(sphere, swarm, budget, 1);
  EXPECT_EQ(s.stop_reason, StopReason::kMaxEvaluations);
  EXPECT_EQ(s.evaluations, 333u);

  // A constant cost never improves after iteration 0: stalled after `stall` more.
  const Problem flat(BoxScaling({0.0}, {1.0}), [](const Eigen::MatrixXd&, std::span<double> c) {
    for (double& v : c) v = 4.0;
  });
  StoppingCriteria stall;
  stall.iterations = 1000;
  stall.stall_iterations = 5;
  s = minimize_pso(flat, swarm, stall, 1);
  EXPECT_EQ(s.stop_reason, StopReason::kStalled);
  EXPECT_EQ(s.iterations, 6u);
}

TEST(Pso, SurvivesNonFiniteCostsWhenTheObjectiveReturnsNaN) {
  // NaN on half the box: every NaN becomes the finite penalty and the other half wins.
  const Problem half(BoxScaling({-1.0}, {1.0}), [](const Eigen::MatrixXd& p, std::span<double> c) {
    for (Eigen::Index j = 0; j < p.cols(); ++j) c[std::size_t(j)] = p(0, j) < 0.0 ? std::nan("") : p(0, j);
  });
  StoppingCriteria stop;
  stop.iterations = 30;
  const Summary s = minimize_hpso(half, HpsoOptions{}, stop, 3);
  EXPECT_TRUE(std::isfinite(s.best_cost));
  EXPECT_GE(s.best_x[0], 0.0);
  EXPECT_LT(s.best_cost, 1e-6);
  for (const auto& h : s.history) EXPECT_TRUE(std::isfinite(h.mean_cost));
}

TEST(PsoOptions, NamesEveryBrokenFieldWhenSeveralAreInvalid) {
  PsoOptions o;
  o.swarm_size = 1;
  o.c1 = -1.0;
  o.velocity_clamp = 2.0;
  o.topology = SwarmTopology::kRing;  // radius 2 needs a swarm of at least 5
  const OptionIssues issues = o.validate();
  ASSERT_EQ(issues.size(), 4u);
  EXPECT_EQ(issues[0].field, "swarm_size");
  EXPECT_EQ(issues[0].value, "1");
  EXPECT_EQ(issues[1].field, "c1");
  EXPECT_EQ(issues[2].field, "neighbours");
  EXPECT_EQ(issues[3].field, "velocity_clamp");
  o = PsoOptions{};
  o.inertia = InertiaSchedule::kConstriction;  // c1 + c2 = 4: chi undefined
  ASSERT_EQ(o.validate().size(), 1u);
  EXPECT_EQ(o.validate()[0].field, "c1 + c2");
  EXPECT_THROW(minimize_pso(TestProblem(TestFunction::kSphere, 2).make_problem(), o, StoppingCriteria{}, 1),
               std::invalid_argument);
}

TEST(Pso, UsesClercsConstrictionFactorWhenPhiIsFourPointOne) {
  // chi(4.1) = 2 / (4.1 - 2 + sqrt(4.1^2 - 16.4)) = 0.7298437881...
  EXPECT_NEAR(constriction_factor(4.1), 0.72984378812835756, 1e-15);
}

}  // namespace
}  // namespace ladrc::optimizer
