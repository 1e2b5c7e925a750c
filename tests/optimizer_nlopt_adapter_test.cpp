// NLopt adapter: names, budget accounting, exceptions through the C callback, stop reasons.

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "optimizer/nlopt_adapter.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "optimizer/test_functions.hpp"

namespace ladrc::optimizer {
namespace {

// Counts every point the objective is handed, independently of the library's counter.
struct CountingSphere {
  std::shared_ptr<std::size_t> calls = std::make_shared<std::size_t>(0);
  Problem problem(std::size_t d = 4) const {
    const TestProblem sphere(TestFunction::kSphere, d, 2);
    auto counter = calls;
    return Problem(BoxScaling(std::vector<double>(d, sphere.lower()), std::vector<double>(d, sphere.upper())),
                   [sphere, counter](const Eigen::MatrixXd& p, std::span<double> c) {
                     for (Eigen::Index j = 0; j < p.cols(); ++j) {
                       c[std::size_t(j)] = sphere(std::span<const double>(p.col(j).data(), std::size_t(p.rows())));
                     }
                     *counter += std::size_t(p.cols());
                   });
  }
};

TEST(NloptAdapter, HonoursTheBudgetWhenAnyAlgorithmRuns) {
  for (const char* name : {"nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:GN_DIRECT_L", "nlopt:GN_ESCH",
                           "nlopt:LN_BOBYQA", "nlopt:LN_SBPLX", "nlopt:LN_COBYLA", "nlopt:G_MLSL_LDS+LN_BOBYQA",
                           "nlopt:GN_MLSL", "nlopt:AUGLAG+LN_SBPLX", "nlopt:LD_LBFGS", "nlopt:LD_MMA"}) {
    OptimizerOptions o;
    o.name = name;
    o.stop.iterations = 0;
    o.stop.budget = 777;
    o.nlopt.xtol_rel = 0.0;
    CountingSphere sphere;
    const Summary s = minimize(sphere.problem(), o);
    EXPECT_LE(s.evaluations, 777u) << name;
    EXPECT_EQ(*sphere.calls, s.evaluations) << name;
    EXPECT_GT(s.evaluations, 0u) << name;
    std::size_t last = 0;
    for (const auto& h : s.history) {
      EXPECT_GE(h.evaluations, last) << name;
      last = h.evaluations;
    }
    EXPECT_EQ(last, s.evaluations) << name;
  }
}

TEST(NloptAdapter, RethrowsTheObjectivesExceptionWhenItThrowsInsideTheCallback) {
  auto calls = std::make_shared<int>(0);
  const Problem throwing(BoxScaling({-1.0, -1.0}, {1.0, 1.0}), [calls](const Eigen::MatrixXd&, std::span<double> c) {
    if (++*calls == 50) throw std::runtime_error("rollout exploded");
    for (double& v : c) v = 1.0;
  });
  for (const char* algorithm : {"LN_BOBYQA", "GN_CRS2_LM", "G_MLSL_LDS"}) {
    *calls = 0;
    NloptOptions o;
    o.algorithm = algorithm;
    StoppingCriteria stop;
    stop.budget = 1000;
    try {
      minimize_nlopt(throwing, o, stop, 1);
      FAIL() << algorithm << ": expected the objective's exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "rollout exploded") << algorithm;
    }
    EXPECT_EQ(*calls, 50) << algorithm << ": NLopt must stop at the throw";
  }
}

TEST(NloptAdapter, ReportsTargetReachedWhenTheTargetIsMet) {
  OptimizerOptions o;
  o.name = "nlopt:LN_BOBYQA";
  o.stop.budget = 5000;
  o.stop.target = 1e-6;
  CountingSphere sphere;
  const Summary s = minimize(sphere.problem(), o);
  EXPECT_EQ(s.stop_reason, StopReason::kTargetReached);
  EXPECT_LE(s.best_cost, 1e-6);
  EXPECT_LT(s.evaluations, 5000u);
}

TEST(NloptAdapter, ParsesAndNamesTheLocalOptimiserWhenGivenAfterPlus) {
  NloptOptions o;
  std::string error;
  ASSERT_TRUE(parse_nlopt_spec("nlopt:g_mlsl_lds+ln_sbplx", o, error)) << error;
  EXPECT_EQ(o.algorithm, "G_MLSL_LDS");
  EXPECT_EQ(o.local_algorithm, "LN_SBPLX");
  EXPECT_TRUE(o.validate().empty());
  EXPECT_EQ(o.canonical_name(), "nlopt:G_MLSL_LDS+LN_SBPLX");
  ASSERT_TRUE(parse_nlopt_spec("nlopt:G_MLSL", o, error));
  EXPECT_EQ(o.canonical_name(), "nlopt:G_MLSL+LN_BOBYQA");  // the documented default local
  ASSERT_TRUE(parse_nlopt_spec("nlopt:GN_DIRECT_L", o, error));
  EXPECT_EQ(o.canonical_name(), "nlopt:GN_DIRECT_L");
  EXPECT_FALSE(parse_nlopt_spec("nlopt:", o, error));
  EXPECT_FALSE(parse_nlopt_spec("nlopt:G_MLSL+", o, error));
}

TEST(NloptAdapter, RefusesUnknownOrMisusedNamesWhenValidated) {
  OptimizerOptions o;
  o.name = "nlopt:GN_NOPE";
  OptionIssues issues = o.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "nlopt.algorithm");
  EXPECT_EQ(issues[0].value, "GN_NOPE");
  o.name = "nlopt:LN_BOBYQA+LN_SBPLX";  // BOBYQA takes no local optimiser
  issues = o.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "nlopt.local_algorithm");
  o.name = "nlopt:GD_STOGO";  // not compiled into Debian's NLopt 2.7.1
  EXPECT_FALSE(o.validate().empty());
  o.name = "cmaes";
  issues = o.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "name");
}

TEST(NloptAdapter, RefusesNewuoaBoundWhenValidatedBecauseItCanHangInsideNlopt) {
  // LN_NEWUOA_BOUND looped forever inside NLopt's MMA subproblem (no callback, so no
  // force_stop) on a shifted 10-d Rosenbrock with a budget of 2000 (stevengj/nlopt#117).
  OptimizerOptions o;
  o.name = "nlopt:LN_NEWUOA_BOUND";
  OptionIssues issues = o.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "nlopt.algorithm");
  EXPECT_NE(issues[0].rule.find("LN_BOBYQA"), std::string::npos) << issues[0].rule;
  o.name = "nlopt:G_MLSL+LN_NEWUOA_BOUND";
  issues = o.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "nlopt.local_algorithm");
}

TEST(NloptAdapter, ReturnsABestPointWhenTheBudgetIsSmallerThanOneGradient) {
  // A derivative-based method needs d + 1 = 5 evaluations per call; with 3 it used to stop
  // after none, reporting best_cost = inf and an empty best_x.
  for (const char* name : {"nlopt:LD_LBFGS", "nlopt:LD_MMA"}) {
    OptimizerOptions o;
    o.name = name;
    o.stop.budget = 3;
    CountingSphere sphere;
    const Summary s = minimize(sphere.problem(4), o);
    EXPECT_EQ(s.evaluations, 1u) << name;
    EXPECT_EQ(*sphere.calls, 1u) << name;
    EXPECT_EQ(s.stop_reason, StopReason::kMaxEvaluations) << name;
    EXPECT_TRUE(std::isfinite(s.best_cost)) << name;
    EXPECT_EQ(s.best_x.size(), 4u) << name;
  }
}

TEST(NloptAdapter, ThrowsInvalidArgumentWhenNloptRefusesTheProblemBeforeAnyEvaluation) {
  // NEWUOA needs d >= 2: NLopt returns INVALID_ARGS without calling back. There is no best
  // point, so a Summary would carry best_cost = inf; the caller gets the reason instead.
  OptimizerOptions o;
  o.name = "nlopt:LN_NEWUOA";
  o.stop.budget = 100;
  const TestProblem line(TestFunction::kSphere, 1);
  try {
    minimize(line.make_problem(), o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("INVALID_ARGS"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("dimension 1"), std::string::npos) << e.what();
  }
}

TEST(NloptAdapter, StopsWithFailureWhenNloptProposesANonFinitePoint) {
  // Costs of +-1e308 alternating every 1e-7 give infinite finite-difference gradients; MMA
  // then proposes a non-finite point. It used to reach the box check as a logic_error and
  // abort the run; now it is never evaluated and the run ends with what it found.
  const Problem sawtooth(BoxScaling({0.0, 0.0}, {1.0, 1.0}), [](const Eigen::MatrixXd& x, std::span<double> c) {
    for (Eigen::Index j = 0; j < x.cols(); ++j) {
      const long k = long(std::floor(x(0, j) * 1e7));
      c[std::size_t(j)] = k % 2 == 0 ? 1e308 : -1e308;
    }
  });
  NloptOptions o;
  o.algorithm = "LD_MMA";
  StoppingCriteria stop;
  stop.budget = 300;
  const Summary s = minimize_nlopt(sawtooth, o, stop, 1);
  EXPECT_EQ(s.stop_reason, StopReason::kFailure);
  EXPECT_NE(s.message.find("non-finite point"), std::string::npos) << s.message;
  EXPECT_GT(s.evaluations, 0u);
  EXPECT_EQ(s.best_x.size(), 2u);
  EXPECT_EQ(s.best_cost, -1e308);
}

TEST(NloptAdapter, HonoursTheBudgetWhenIterationsTimesBlockSizeWouldOverflow) {
  // (2^62 + 1) x 4 wraps to 4 in 64 bits: the run used to stop after 4 evaluations.
  OptimizerOptions o;
  o.name = "nlopt:GN_CRS2_LM";
  o.stop.iterations = (std::size_t(1) << 62) + 1;
  o.nlopt.evaluations_per_iteration = 4;
  o.stop.budget = 500;
  CountingSphere sphere;
  const Summary s = minimize(sphere.problem(), o);
  EXPECT_EQ(s.evaluations, 500u);
  EXPECT_EQ(s.stop_reason, StopReason::kMaxEvaluations);
}

}  // namespace
}  // namespace ladrc::optimizer
