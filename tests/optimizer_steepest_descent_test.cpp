// Steepest descent: convergence on quadratics (analytic minimiser), the wall, and one
// batch per gradient.

#include <cmath>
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
  options.max_iterations = 500;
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
  options.max_iterations = 200;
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
    options.max_iterations = 3;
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
    stop.max_evaluations = budget;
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
  stop.max_iterations = 3;
  SteepestDescentOptions options;
  options.max_iterations = 300;
  const Summary s = minimize_steepest_descent(q.problem(), options, stop, 5);
  EXPECT_EQ(s.iterations, 3u);
  EXPECT_EQ(s.local_searches, 3u);
  EXPECT_LT(s.best_cost, 1e-12);
  EXPECT_EQ(s.stop_reason, StopReason::kMaxIterations);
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
