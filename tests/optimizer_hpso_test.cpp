// HPSO (PSO + steepest descent on the global best, the paper's Table 2): convergence on sphere
// and Rosenbrock, HPSO against PSO at equal budget, the descents' share of the budget.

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

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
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

}  // namespace
}  // namespace ladrc::optimizer
