// pagmo2 peers: budget, box, seeds, batch evaluation, stop reasons. Compiled to tests only in
// a build that found pagmo2 (LADRC_HAVE_PAGMO, set by linking ladrc::optimizer_pagmo).

#ifdef LADRC_HAVE_PAGMO

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "compare/bench_optimizers.hpp"
#include "optimizer/pagmo/pagmo_adapter.hpp"
#include "optimizer/test_functions.hpp"

namespace ladrc::optimizer {
namespace {

const char* const kAlgorithms[] = {"pso", "pso_gen", "cmaes", "sade", "de1220"};

// Wraps a test function and records, independently of the library, every batch it is
// handed and every point that leaves the user box.
struct Recorded {
  std::shared_ptr<std::size_t> calls = std::make_shared<std::size_t>(0);
  std::shared_ptr<std::size_t> outside = std::make_shared<std::size_t>(0);
  std::shared_ptr<std::vector<std::size_t>> batches = std::make_shared<std::vector<std::size_t>>();

  Problem problem(TestFunction f, std::size_t d, std::uint64_t shift = 3) const {
    const TestProblem t(f, d, shift);
    auto c = calls;
    auto o = outside;
    auto b = batches;
    return Problem(BoxScaling(std::vector<double>(d, t.lower()), std::vector<double>(d, t.upper())),
                   [t, c, o, b](const Eigen::MatrixXd& p, std::span<double> costs) {
                     for (Eigen::Index j = 0; j < p.cols(); ++j) {
                       for (Eigen::Index i = 0; i < p.rows(); ++i) {
                         if (p(i, j) < t.lower() || p(i, j) > t.upper()) ++*o;
                       }
                       costs[std::size_t(j)] = t(std::span<const double>(p.col(j).data(), std::size_t(p.rows())));
                     }
                     *c += std::size_t(p.cols());
                     b->push_back(std::size_t(p.cols()));
                   });
  }
};

PagmoOptions options_for(const std::string& algorithm, std::size_t population = 20) {
  PagmoOptions o;
  o.algorithm = algorithm;
  o.population = population;
  return o;
}

TEST(PagmoAdapter, SpendsExactlyTheBudgetInsideTheBoxWhenEveryAlgorithmRunsOnRosenbrock) {
  for (const char* name : kAlgorithms) {
    StoppingCriteria stop;
    stop.iterations = 0;
    stop.budget = 1234;  // not a multiple of the population: the last generation is cut
    Recorded r;
    // pagmo's sade and de1220 stop on a flat population (ftol/xtol 1e-6) only near the
    // optimum; rosenbrock-5 is far from flat after 1234 evaluations.
    const Summary s = minimize_pagmo(r.problem(TestFunction::kRosenbrock, 5), options_for(name), stop, 7);
    EXPECT_EQ(s.evaluations, 1234u) << name;
    EXPECT_EQ(*r.calls, 1234u) << name;
    EXPECT_EQ(*r.outside, 0u) << name;
    EXPECT_EQ(s.stop_reason, StopReason::kMaxEvaluations) << name;
    EXPECT_EQ(s.optimizer, std::string("pagmo:") + name);
    ASSERT_FALSE(s.history.empty()) << name;
    EXPECT_EQ(s.history.back().evaluations, 1234u) << name;
    EXPECT_EQ(s.history.front().evaluations, 20u) << name << ": iteration 0 is the initial population";
    EXPECT_LT(s.best_cost, s.history.front().best_cost) << name << ": it must improve on the initial population";
  }
}

TEST(PagmoAdapter, GivesBitIdenticalResultsWhenRunTwiceWithTheSameSeed) {
  for (const char* name : kAlgorithms) {
    StoppingCriteria stop;
    stop.iterations = 0;
    stop.budget = 1000;
    Recorded a, b, c;
    const Summary first = minimize_pagmo(a.problem(TestFunction::kRastrigin, 4), options_for(name), stop, 11);
    const Summary again = minimize_pagmo(b.problem(TestFunction::kRastrigin, 4), options_for(name), stop, 11);
    const Summary other = minimize_pagmo(c.problem(TestFunction::kRastrigin, 4), options_for(name), stop, 12);
    EXPECT_EQ(first.best_x, again.best_x) << name;
    EXPECT_EQ(first.best_cost, again.best_cost) << name;
    EXPECT_EQ(first.evaluations, again.evaluations) << name;
    EXPECT_NE(first.best_x, other.best_x) << name << ": another seed must give another run";
  }
}

TEST(PagmoAdapter, EvaluatesWholeGenerationsAsOneBatchWhenTheAlgorithmHasBatchEvaluation) {
  StoppingCriteria stop;
  stop.iterations = 0;
  stop.budget = 250;
  Recorded gen, plain;
  minimize_pagmo(gen.problem(TestFunction::kSphere, 3), options_for("pso_gen", 50), stop, 1);
  // Initial population and four generations of 50 each, one batch apiece.
  EXPECT_EQ(*gen.batches, (std::vector<std::size_t>{50, 50, 50, 50, 50}));
  minimize_pagmo(plain.problem(TestFunction::kSphere, 3), options_for("cmaes", 50), stop, 1);
  // cmaes (no batch evaluation in pagmo 2.18): the initial population as a batch, then
  // one point per call.
  ASSERT_EQ(plain.batches->size(), 201u);
  EXPECT_EQ(plain.batches->front(), 50u);
  EXPECT_EQ(plain.batches->back(), 1u);
}

TEST(PagmoAdapter, SolvesTheSphereWhenGivenAModestBudget) {
  for (const char* name : kAlgorithms) {
    StoppingCriteria stop;
    stop.iterations = 0;
    stop.budget = 20000;
    Recorded r;
    const Summary s = minimize_pagmo(r.problem(TestFunction::kSphere, 5), options_for(name), stop, 5);
    // The sphere's box is [-5.12, 5.12]^5 (initial costs ~40): every method gets close.
    EXPECT_LT(s.best_cost, 1e-2) << name;
    EXPECT_LE(s.evaluations, 20000u) << name;
  }
}

TEST(PagmoAdapter, StopsAtTheTargetAndAtTheIterationLimit) {
  StoppingCriteria stop;
  stop.iterations = 0;
  stop.budget = 50000;
  stop.target = 1.0;
  Recorded r;
  const Summary s = minimize_pagmo(r.problem(TestFunction::kSphere, 3), options_for("sade"), stop, 2);
  EXPECT_EQ(s.stop_reason, StopReason::kTargetReached);
  EXPECT_LE(s.best_cost, 1.0);
  EXPECT_LT(s.evaluations, 50000u);

  StoppingCriteria iterations;
  iterations.iterations = 6;
  Recorded q;
  const Summary t = minimize_pagmo(q.problem(TestFunction::kSphere, 3), options_for("pso"), iterations, 2);
  EXPECT_EQ(t.stop_reason, StopReason::kMaxIterations);
  EXPECT_EQ(t.iterations, 6u);
  EXPECT_EQ(t.evaluations, 6u * 20u);
}

TEST(PagmoAdapter, RethrowsTheObjectivesExceptionWhenItThrowsInsideEvolve) {
  auto calls = std::make_shared<int>(0);
  const Problem throwing(BoxScaling({-1.0, -1.0}, {1.0, 1.0}), [calls](const Eigen::MatrixXd& p, std::span<double> c) {
    *calls += int(p.cols());
    if (*calls > 60) throw std::runtime_error("rollout exploded");
    // Costs must differ: a flat population makes cmaes, sade and de1220 stop at once.
    for (Eigen::Index j = 0; j < p.cols(); ++j) c[std::size_t(j)] = p.col(j).squaredNorm();
  });
  StoppingCriteria stop;
  stop.budget = 1000;
  stop.iterations = 0;
  for (const char* name : kAlgorithms) {
    *calls = 0;
    EXPECT_THROW(minimize_pagmo(throwing, options_for(name), stop, 1), std::runtime_error) << name;
  }
}

TEST(PagmoAdapter, RefusesUnknownNamesAndTooSmallPopulationsWithTheFieldNamed) {
  PagmoOptions o;
  std::string error;
  EXPECT_FALSE(parse_pagmo_spec("pagmo:nsga2", o, error));
  EXPECT_NE(error.find("nsga2"), std::string::npos);
  EXPECT_TRUE(parse_pagmo_spec("pagmo:CMAES", o, error));
  EXPECT_EQ(o.algorithm, "cmaes");
  o.population = 4;
  const OptionIssues issues = o.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "population");
  EXPECT_NE(issues[0].rule.find(">= 5"), std::string::npos);

  OptimizerOptions via_app;
  via_app.name = "pagmo:sade";
  via_app.pso.swarm_size = 6;
  const OptionIssues app_issues = compare::validate_bench_optimizer(via_app);
  ASSERT_EQ(app_issues.size(), 1u);
  EXPECT_EQ(app_issues[0].field, "pso.swarm_size");
}

}  // namespace
}  // namespace ladrc::optimizer

#endif  // LADRC_HAVE_PAGMO
