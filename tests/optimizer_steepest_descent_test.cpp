// Steepest descent: convergence on quadratics (analytic minimiser), the wall, and one
// batch per gradient.

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "optimizer/counted_objective.hpp"
#include "optimizer/steepest_descent.hpp"

namespace ladrc::optimizer {
namespace {

// f(x) = sum a_i (x_i - c_i)^2 on [-1, 2]^d (user box), curvatures a = 1..4 (condition 4).
struct Quadratic {
  std::vector<double> c;
  std::vector<std::size_t>* batch_sizes = nullptr;

  Problem problem() const {
    const std::size_t d = c.size();
    auto self = *this;
    return Problem(BoxScaling(std::vector<double>(d, -1.0), std::vector<double>(d, 2.0)),
                   [self](const Eigen::MatrixXd& p, std::span<double> costs) {
                     if (self.batch_sizes) self.batch_sizes->push_back(std::size_t(p.cols()));
                     for (Eigen::Index j = 0; j < p.cols(); ++j) {
                       double s = 0.0;
                       for (std::size_t i = 0; i < self.c.size(); ++i) {
                         const double e = p(Eigen::Index(i), j) - self.c[i];
                         s += double(1 + i % 4) * e * e;
                       }
                       costs[std::size_t(j)] = s;
                     }
                   });
  }
};

TEST(SteepestDescent, ConvergesToTheMinimiserWhenTheCostIsQuadratic) {
  const Quadratic q{{0.3, -0.2, 1.1, 0.7, 0.0}};
  const Problem problem = q.problem();
  CountedObjective objective(problem, 0);
  SteepestDescentOptions options;
  options.descent_iterations = 500;
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(5, 0.9);
  double f0 = 0.0;
  ASSERT_TRUE(objective.evaluate_one(x0, f0));
  const DescentResult r = descend(objective, x0, f0, options);
  const Eigen::VectorXd x = problem.box.to_user(r.x);
  for (std::size_t i = 0; i < q.c.size(); ++i) EXPECT_NEAR(x[Eigen::Index(i)], q.c[i], 1e-6) << i;
  EXPECT_LT(r.cost, 1e-12);
  EXPECT_EQ(r.reason, StopReason::kConverged) << r.message;
}

TEST(SteepestDescent, StopsOnTheWallWhenTheMinimiserIsOutsideTheBox) {
  // c_0 = 3 lies beyond the upper bound 2: the constrained minimiser is x_0 = 2.
  const Quadratic q{{3.0, 0.5}};
  const Problem problem = q.problem();
  CountedObjective objective(problem, 0);
  SteepestDescentOptions options;
  options.descent_iterations = 200;
  const Eigen::Vector2d x0(0.2, 0.2);
  double f0 = 0.0;
  ASSERT_TRUE(objective.evaluate_one(x0, f0));
  const DescentResult r = descend(objective, x0, f0, options);
  const Eigen::VectorXd x = problem.box.to_user(r.x);
  EXPECT_EQ(x[0], 2.0);
  EXPECT_NEAR(x[1], 0.5, 1e-6);
  EXPECT_NEAR(r.cost, 1.0, 1e-10);  // a_0 (2 - 3)^2
}

TEST(SteepestDescent, EvaluatesEachGradientAsOneBatchWhenCentralOrForward) {
  for (GradientScheme scheme : {GradientScheme::kCentral, GradientScheme::kForward}) {
    std::vector<std::size_t> sizes;
    Quadratic q{{0.1, 0.2, 0.3}};
    q.batch_sizes = &sizes;
    const Problem problem = q.problem();
    CountedObjective objective(problem, 0);
    SteepestDescentOptions options;
    options.gradient = scheme;
    options.descent_iterations = 3;
    const Eigen::Vector3d x0(0.5, 0.5, 0.5);
    double f0 = 0.0;
    objective.evaluate_one(x0, f0);
    sizes.clear();
    descend(objective, x0, f0, options);
    ASSERT_FALSE(sizes.empty());
    EXPECT_EQ(sizes.front(), scheme == GradientScheme::kCentral ? 6u : 3u);
    for (std::size_t s : sizes) EXPECT_TRUE(s == 1 || s == sizes.front()) << s;  // line search: single points
  }
}

TEST(SteepestDescent, NeverExceedsTheBudgetWhenTheBudgetEndsMidDescent) {
  for (std::size_t budget : {1u, 5u, 7u, 13u, 50u}) {
    std::vector<std::size_t> sizes;
    Quadratic q{{0.1, 0.2, 0.3}};
    q.batch_sizes = &sizes;
    const Problem problem = q.problem();
    StoppingCriteria stop;
    stop.budget = budget;
    const Summary s = minimize_steepest_descent(problem, SteepestDescentOptions{}, stop, 1);
    std::size_t calls = 0;
    for (std::size_t n : sizes) calls += n;
    EXPECT_EQ(calls, s.evaluations);
    EXPECT_LE(s.evaluations, budget);
    EXPECT_EQ(s.stop_reason, StopReason::kMaxEvaluations);
  }
}

TEST(SteepestDescent, MultiStartFindsTheQuadraticMinimumWhenRunAsSd) {
  const Quadratic q{{0.3, -0.2, 1.1}};
  StoppingCriteria stop;
  stop.iterations = 3;
  SteepestDescentOptions options;
  options.descent_iterations = 300;
  const Summary s = minimize_steepest_descent(q.problem(), options, stop, 5);
  EXPECT_EQ(s.iterations, 3u);
  EXPECT_EQ(s.local_searches, 3u);
  EXPECT_LT(s.best_cost, 1e-12);
  EXPECT_EQ(s.stop_reason, StopReason::kMaxIterations);
}

TEST(SteepestDescent, StopsAtItsOwnEvaluationLimitWhenGivenOne) {
  for (std::size_t limit : {3u, 4u, 10u, 25u}) {
    const Quadratic q{{0.1, 0.2, 0.3}};
    const Problem problem = q.problem();
    CountedObjective objective(problem, 0);
    SteepestDescentOptions options;
    options.gradient = GradientScheme::kForward;
    options.descent_iterations = 100;
    const Eigen::Vector3d x0(0.9, 0.9, 0.9);
    double f0 = 0.0;
    objective.evaluate_one(x0, f0);
    const DescentResult r = descend(objective, x0, f0, options, DescentLimits{-INFINITY, 0.0, limit});
    EXPECT_LE(r.evaluations, limit) << limit;
    EXPECT_EQ(objective.evaluations() - 1, r.evaluations) << limit;
    // A forward gradient is 3 points: the limit leaves fewer than 3 unusable, not overspent.
    EXPECT_GE(r.evaluations + 3, limit) << limit;
    EXPECT_EQ(r.reason, StopReason::kMaxEvaluations) << limit;
  }
}

TEST(SteepestDescent, GrowsAShortFirstStepWhenExpansionIsOn) {
  // From 0.9 towards the minimiser at 0.1 (unit 0.3667) along one axis: a first step of 0.01
  // is accepted, and growth doubles it while the cost keeps falling.
  const Quadratic q{{0.1}};
  const Problem problem = q.problem();
  SteepestDescentOptions options;
  options.gradient = GradientScheme::kForward;
  options.descent_iterations = 1;
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, (0.9 + 1.0) / 3.0);
  double f0 = 0.0;
  CountedObjective plain(problem, 0);
  plain.evaluate_one(x0, f0);
  const DescentResult short_step = descend(plain, x0, f0, options, DescentLimits{-INFINITY, 0.01, 0});
  options.descent_expansions = 5;
  CountedObjective grown(problem, 0);
  grown.evaluate_one(x0, f0);
  const DescentResult longer = descend(grown, x0, f0, options, DescentLimits{-INFINITY, 0.01, 0});
  EXPECT_NEAR(x0[0] - short_step.x[0], 0.01, 1e-12);
  // The minimiser is 0.2667 away: steps 0.02, 0.04, 0.08, 0.16 each lower the cost, and 0.32
  // (0.053 past it) is still closer than 0.16 (0.107 short): all five expansions are taken.
  EXPECT_NEAR(longer.last_step, 0.32, 1e-12);
  EXPECT_LT(longer.cost, short_step.cost);
  EXPECT_EQ(longer.evaluations, short_step.evaluations + 5);
}

TEST(SteepestDescentOptions, ListsEveryIssueWhenSeveralFieldsAreWrong) {
  SteepestDescentOptions o;
  o.initial_step = 0.0;
  o.backtrack = 1.0;
  o.fd_step = -1.0;
  const OptionIssues issues = o.validate();
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].field, "initial_step");
  EXPECT_EQ(issues[1].field, "fd_step");
  EXPECT_EQ(issues[2].field, "backtrack");
}

}  // namespace
}  // namespace ladrc::optimizer
