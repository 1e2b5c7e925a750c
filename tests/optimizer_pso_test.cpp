// PSO and HPSO: convergence on sphere and Rosenbrock, HPSO vs PSO at equal budget, the box,
// the budget, stop reasons and option validation.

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

namespace ladrc::optimizer {
namespace {

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

StoppingCriteria budget_only(std::size_t budget) {
  StoppingCriteria stop;
  stop.max_iterations = 0;
  stop.max_evaluations = budget;
  return stop;
}

TEST(Hpso, ReachesTheSphereOptimumWhenGivenFiveThousandEvaluations) {
  const TestProblem sphere(TestFunction::kSphere, 5, 11);  // shifted: the box centre is no help
  // The default refinements are short and capped at a tenth of the evaluations (tuned on the
  // rugged tuning costs), so they polish a smooth bowl less far than long central-difference
  // descents do: measured 6.2e-8 (default) against below 1e-12 (long descents, no cap).
  const Summary s = minimize_hpso(sphere.make_problem(), HpsoOptions{}, budget_only(5000), 1);
  EXPECT_LT(s.best_cost, 1e-6);
  EXPECT_EQ(s.evaluations, 5000u);
  EXPECT_GT(s.local_improvements, 0u);

  HpsoOptions long_descents;
  long_descents.refinement.descent = SteepestDescentOptions{};  // central differences, 20 iterations
  long_descents.refinement.descent_share = 1.0;
  long_descents.refinement.resume_descent = true;
  const Summary p = minimize_hpso(sphere.make_problem(), long_descents, budget_only(5000), 1);
  EXPECT_LT(p.best_cost, 1e-12);
  EXPECT_LT(distance(p.best_x, sphere.minimizer()), 1e-6);
}

TEST(Hpso, ReachesTheRosenbrockOptimumWhenGivenTwentyThousandEvaluations) {
  // Shifted 2-D Rosenbrock on [-5, 10]^2; measured best costs for seeds 1..5:
  // 1.2e-5, 4.7e-6, 1.0e-7, 5.9e-10, 1.2e-6 (the valley floor is flat: cost 1e-5 is
  // within about 1e-2 of the minimiser).
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const TestProblem rosen(TestFunction::kRosenbrock, 2, seed);
    const Summary s = minimize_hpso(rosen.make_problem(), HpsoOptions{}, budget_only(20000), seed);
    EXPECT_LT(s.best_cost, 1e-4) << "seed " << seed;
    EXPECT_LT(distance(s.best_x, rosen.minimizer()), 5e-2) << "seed " << seed;
  }
}

TEST(Hpso, BeatsPsoOnRosenbrockWhenBudgetsAreEqual) {
  // Shifted 5-D Rosenbrock, 20000 evaluations each, seeds 1..5, default options (growing
  // ring, short refinements within a tenth of the evaluations). Measured medians: pso 0.62,
  // hpso 0.32; hpso won 5 of 5.
  std::vector<double> pso, hpso;
  int hpso_wins = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Problem problem = TestProblem(TestFunction::kRosenbrock, 5, seed).make_problem();
    const double p = minimize_pso(problem, PsoOptions{}, budget_only(20000), seed).best_cost;
    const double h = minimize_hpso(problem, HpsoOptions{}, budget_only(20000), seed).best_cost;
    pso.push_back(p);
    hpso.push_back(h);
    hpso_wins += h < p ? 1 : 0;
  }
  std::printf("rosenbrock-5 @20000: median pso %.3g, median hpso %.3g, hpso wins %d/5\n", median(pso), median(hpso),
              hpso_wins);
  EXPECT_LT(median(hpso), 0.7 * median(pso));
  EXPECT_GE(hpso_wins, 4);
}

TEST(Hpso, KeepsItsDescentsWithinTheirShareWhenAShareIsSet) {
  for (double share : {0.05, 0.1, 0.3}) {
    const Problem problem = TestProblem(TestFunction::kRosenbrock, 5, 2).make_problem();
    HpsoOptions o;
    o.refinement.descent_share = share;
    // Descents long enough to want more than any of these shares (the default ones stop
    // after three iterations and would not test the cap).
    o.refinement.descent = SteepestDescentOptions{};
    o.refinement.resume_descent = true;
    const Summary s = minimize_hpso(problem, o, budget_only(20000), 4);
    EXPECT_GT(s.local_evaluations, 0u) << share;
    EXPECT_LE(double(s.local_evaluations), share * double(s.evaluations)) << share;
    // The allowance is used, not just respected (Rosenbrock's valley keeps the descents busy;
    // measured 0.988 of it at share 0.3, where the last iterations improve gbest rarely).
    EXPECT_GT(double(s.local_evaluations), 0.95 * share * double(s.evaluations)) << share;
  }
}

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

// An objective that records every point it is handed outside the user's box. The minimum
// is the upper corner, so the swarm keeps hitting the walls; two dimensions are log-scaled.
struct WallHugger {
  std::shared_ptr<std::atomic<int>> outside = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<long>> calls = std::make_shared<std::atomic<long>>(0);

  Problem problem(std::shared_ptr<const BatchEvaluator> evaluator) const {
    auto box = std::make_shared<BoxScaling>(
        std::vector<double>{-1.0, 0.01, 1e-3, 5.0}, std::vector<double>{1.0, 100.0, 1e3, 6.0},
        std::vector<Scaling>{Scaling::kLinear, Scaling::kLog, Scaling::kLog, Scaling::kLinear});
    auto outside_count = outside;
    auto call_count = calls;
    PointObjective f = [box, outside_count, call_count](std::span<const double> x) {
      ++*call_count;
      double s = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!(x[i] >= box->lower()[i] && x[i] <= box->upper()[i])) ++*outside_count;
        const double e = (x[i] - box->upper()[i]) / (box->upper()[i] - box->lower()[i]);
        s += e * e;
      }
      return s;
    };
    return Problem(*box, make_batch_objective(f, std::move(evaluator)), "wall-hugger");
  }
};

TEST(Minimize, NeverEvaluatesOutsideTheBoxWhenTheOptimumIsACorner) {
  std::vector<OptimizerOptions> variants;
  for (BoundHandling b : {BoundHandling::kReflect, BoundHandling::kClamp}) {
    for (const char* name : {"pso", "hpso"}) {
      OptimizerOptions o;
      o.optimizer = name;
      o.pso.bounds = b;
      variants.push_back(o);
    }
  }
  OptimizerOptions constricted;
  constricted.optimizer = "pso";
  constricted.pso.inertia = InertiaSchedule::kConstriction;
  constricted.pso.c1 = constricted.pso.c2 = 2.05;
  constricted.pso.velocity_clamp = 1.0;
  variants.push_back(constricted);
  for (const char* name : {"sd", "nlopt:GN_CRS2_LM", "nlopt:LN_BOBYQA", "nlopt:GN_DIRECT_L", "nlopt:LN_NELDERMEAD",
                           "nlopt:G_MLSL_LDS+LN_SBPLX", "nlopt:LD_LBFGS", "nlopt:GN_ISRES"}) {
    OptimizerOptions o;
    o.optimizer = name;
    variants.push_back(o);
  }
  for (OptimizerOptions& o : variants) {
    o.stop.max_iterations = 0;
    o.stop.max_evaluations = 3000;
    WallHugger hugger;
    const Summary s = minimize(hugger.problem(std::make_shared<OpenMpEvaluator>(2)), o);
    EXPECT_EQ(hugger.outside->load(), 0) << o.optimizer << " bounds " << to_string(o.pso.bounds);
    EXPECT_EQ(hugger.calls->load(), long(s.evaluations)) << o.optimizer;
    EXPECT_LE(s.evaluations, 3000u) << o.optimizer;
  }
}

TEST(Minimize, SpendsExactlyTheBudgetWhenItIsNotAMultipleOfTheSwarm) {
  for (const char* name : {"pso", "hpso"}) {
    for (std::size_t budget : {1u, 99u, 101u, 1234u, 4321u}) {
      OptimizerOptions o;
      o.optimizer = name;
      o.stop = budget_only(budget);
      WallHugger hugger;
      const Summary s = minimize(hugger.problem(std::make_shared<SerialEvaluator>()), o);
      EXPECT_EQ(hugger.calls->load(), long(budget)) << name << " budget " << budget;
      EXPECT_EQ(s.evaluations, budget) << name;
      EXPECT_EQ(s.stop_reason, StopReason::kMaxEvaluations) << name;
      ASSERT_FALSE(s.history.empty());
      EXPECT_EQ(s.history.back().evaluations, budget);
    }
  }
}

TEST(Minimize, GivesBitIdenticalResultsWhenRunOnOneAndTwoThreads) {
  for (const char* name : {"pso", "hpso", "sd", "nlopt:GN_CRS2_LM", "nlopt:G_MLSL_LDS+LN_BOBYQA", "ring-hpso"}) {
    OptimizerOptions o;
    o.optimizer = name;
    if (o.optimizer == "ring-hpso") {
      o.optimizer = "hpso";
      o.pso.topology = SwarmTopology::kRing;
    }
    o.seed = 77;
    o.stop = budget_only(4000);
    const TestProblem rastrigin(TestFunction::kRastrigin, 6, 3);
    const Summary one = minimize(rastrigin.make_problem(std::make_shared<OpenMpEvaluator>(1)), o);
    const Summary two = minimize(rastrigin.make_problem(std::make_shared<OpenMpEvaluator>(2)), o);
    EXPECT_EQ(one.best_x, two.best_x) << name;  // operator== on doubles: bit-identical
    EXPECT_EQ(one.best_cost, two.best_cost) << name;
    EXPECT_EQ(one.evaluations, two.evaluations) << name;
    ASSERT_EQ(one.history.size(), two.history.size()) << name;
    for (std::size_t k = 0; k < one.history.size(); ++k) {
      EXPECT_EQ(one.history[k].best_cost, two.history[k].best_cost) << name << " iteration " << k;
      EXPECT_EQ(one.history[k].mean_cost, two.history[k].mean_cost) << name << " iteration " << k;
    }
    if (std::string(name).find("LDS") == std::string::npos) {  // MLSL-LDS is quasi-random by design
      o.seed = 78;
      const Summary other = minimize(rastrigin.make_problem(), o);
      EXPECT_NE(one.best_x, other.best_x) << name << ": the seed must matter";
    }
  }
}

TEST(Pso, StopsForTheRightReasonWhenEachCriterionBindsFirst) {
  const Problem sphere = TestProblem(TestFunction::kSphere, 3, 1).make_problem();
  PsoOptions swarm;
  swarm.swarm_size = 20;

  StoppingCriteria iterations;
  iterations.max_iterations = 7;
  Summary s = minimize_pso(sphere, swarm, iterations, 1);
  EXPECT_EQ(s.stop_reason, StopReason::kMaxIterations);
  EXPECT_EQ(s.iterations, 7u);
  EXPECT_EQ(s.evaluations, 140u);
  EXPECT_EQ(s.history.size(), 7u);

  StoppingCriteria target;
  target.max_iterations = 1000;
  target.target_cost = 1e-3;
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
  stall.max_iterations = 1000;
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
  stop.max_iterations = 30;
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
