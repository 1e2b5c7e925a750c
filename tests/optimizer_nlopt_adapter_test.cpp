// NLopt adapter: names, budget accounting, exceptions through the C callback, stop reasons.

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
    o.optimizer = name;
    o.stop.max_iterations = 0;
    o.stop.max_evaluations = 777;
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
    stop.max_evaluations = 1000;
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
  o.optimizer = "nlopt:LN_BOBYQA";
  o.stop.max_evaluations = 5000;
  o.stop.target_cost = 1e-6;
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
  o.optimizer = "nlopt:GN_NOPE";
  OptionIssues issues = o.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "nlopt.algorithm");
  EXPECT_EQ(issues[0].value, "GN_NOPE");
  o.optimizer = "nlopt:LN_BOBYQA+LN_SBPLX";  // BOBYQA takes no local optimiser
  issues = o.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "nlopt.local_algorithm");
  o.optimizer = "nlopt:GD_STOGO";  // not compiled into Debian's NLopt 2.7.1
  EXPECT_FALSE(o.validate().empty());
  o.optimizer = "cmaes";
  issues = o.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "optimizer");
}

}  // namespace
}  // namespace ladrc::optimizer
