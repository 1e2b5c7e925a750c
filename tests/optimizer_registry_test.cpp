// minimize(), the registry every optimiser is reached through: the box, the budget and
// thread-count independence, whatever the method.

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
      o.name = name;
      o.pso.bounds = b;
      variants.push_back(o);
    }
  }
  OptimizerOptions constricted;
  constricted.name = "pso";
  constricted.pso.inertia = InertiaSchedule::kConstriction;
  constricted.pso.c1 = constricted.pso.c2 = 2.05;
  constricted.pso.velocity_clamp = 1.0;
  variants.push_back(constricted);
  for (const char* name : {"sd", "nlopt:GN_CRS2_LM", "nlopt:LN_BOBYQA", "nlopt:GN_DIRECT_L", "nlopt:LN_NELDERMEAD",
                           "nlopt:G_MLSL_LDS+LN_SBPLX", "nlopt:LD_LBFGS", "nlopt:GN_ISRES"}) {
    OptimizerOptions o;
    o.name = name;
    variants.push_back(o);
  }
  for (OptimizerOptions& o : variants) {
    o.stop.iterations = 0;
    o.stop.budget = 3000;
    WallHugger hugger;
    const Summary s = minimize(hugger.problem(std::make_shared<OpenMpEvaluator>(2)), o);
    EXPECT_EQ(hugger.outside->load(), 0) << o.name << " bounds " << to_string(o.pso.bounds);
    EXPECT_EQ(hugger.calls->load(), long(s.evaluations)) << o.name;
    EXPECT_LE(s.evaluations, 3000u) << o.name;
  }
}

TEST(Minimize, SpendsExactlyTheBudgetWhenItIsNotAMultipleOfTheSwarm) {
  for (const char* name : {"pso", "hpso"}) {
    for (std::size_t budget : {1u, 99u, 101u, 1234u, 4321u}) {
      OptimizerOptions o;
      o.name = name;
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
    o.name = name;
    if (o.name == "ring-hpso") {
      o.name = "hpso";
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

}  // namespace
}  // namespace ladrc::optimizer
