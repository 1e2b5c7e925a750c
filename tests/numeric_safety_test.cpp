// Numeric safety (issue 10, item 4): whatever gains an optimiser proposes — unstable loops,
// bandwidths from 1e-6 to 1e6, the aircraft flown into the ground — a rollout ends with a
// finite cost and the optimiser never receives NaN or Inf. Gains the cascade cannot be
// built from (b0, w0 or wc zero, negative, not finite) are refused at the door; the loaders
// already refuse them in files (tests/bad_input_test.cpp), so they are tested here at the
// objectives layer the loaders feed.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "config/gains_file.hpp"
#include "config/job_loader.hpp"
#include "config/scenario_loader.hpp"
#include "objectives/controller_setup.hpp"
#include "objectives/cost.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/prepared_scenario.hpp"
#include "test_support.hpp"
#include "tuning/stage_setup.hpp"

namespace ladrc {
namespace {

using control::Loop;
using objectives::LadrcGainSet;

const plant::QuadrotorParams kNominal{};

config::Job quick_job() { return config::load_job(testing::source_path("configs/quick.json")); }

TEST(NumericSafety, CascadeRefusesZeroNegativeAndNonFiniteGainsOfEveryLoop) {
  const double bad[] = {0.0,
                        -1.0,
                        -0.0,
                        std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (Loop loop : control::kAllLoops) {
    for (int field = 0; field < 3; ++field) {
      for (double v : bad) {
        LadrcGainSet gains = config::hand_picked_gains().ladrc;
        control::LadrcGains<double>& g = gains[control::loop_index(loop)];
        (field == 0 ? g.b0 : field == 1 ? g.w0 : g.wc) = v;
        EXPECT_THROW((void)objectives::make_ladrc_cascade(kNominal, gains), std::invalid_argument)
            << control::loop_name(loop) << " field " << field << " = " << v;
      }
    }
  }
}

TEST(NumericSafety, ExtremeBandwidthsAndTinyB0FlyToAFiniteCost) {
  const config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_hover_noise.json"));
  const simulation::PreparedScenario prepared = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  const objectives::CostSpec spec;
  // Every loop at once at each extreme, and each loop alone, for both observers.
  const double extremes[] = {1e-6, 1e-3, 1e3, 1e6};
  int flights = 0;
  for (auto eso : {control::EsoDiscretisation::kZeroOrderHold, control::EsoDiscretisation::kEuler}) {
    for (int field = 0; field < 3; ++field) {
      for (double v : extremes) {
        for (int only = -1; only < control::kLoopCount; ++only) {
          LadrcGainSet gains = config::hand_picked_gains().ladrc;
          for (int l = 0; l < control::kLoopCount; ++l) {
            if (only >= 0 && l != only) continue;
            (field == 0 ? gains[l].b0 : field == 1 ? gains[l].w0 : gains[l].wc) = v;
          }
          const auto cascade = objectives::make_ladrc_cascade(loaded.plant, gains, eso);
          const simulation::RolloutMetrics m = simulation::fly(prepared, cascade);
          const double cost = objectives::rollout_cost(spec, m);
          ASSERT_TRUE(std::isfinite(cost)) << "field " << field << " = " << v << " loop " << only;
          if (m.diverged) {
            EXPECT_GE(cost, spec.divergence_penalty);
            EXPECT_LE(cost, 2.0 * spec.divergence_penalty);
          }
          ++flights;
        }
      }
    }
  }
  EXPECT_EQ(flights, 2 * 3 * 4 * (control::kLoopCount + 1));
}

TEST(NumericSafety, FlyingIntoTheGroundEndsEarlyWithAFinitePenalty) {
  config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_hover_noise.json"));
  loaded.scenario.references[static_cast<int>(simulation::Channel::kZ)] = {};
  loaded.scenario.references[static_cast<int>(simulation::Channel::kZ)].initial = -20.0;
  const auto prepared = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  for (const LadrcGainSet& gains : {config::hand_picked_gains().ladrc, [] {
                                      LadrcGainSet g = config::hand_picked_gains().ladrc;
                                      for (auto& l : g) l.wc *= 50.0;  // aggressive: hits harder
                                      return g;
                                    }()}) {
    const simulation::RolloutMetrics m = simulation::fly(prepared, objectives::make_ladrc_cascade(loaded.plant, gains));
    ASSERT_TRUE(m.diverged);
    EXPECT_LT(m.flown_time, loaded.scenario.duration);
    const double cost = objectives::rollout_cost(objectives::CostSpec{}, m);
    EXPECT_TRUE(std::isfinite(cost));
    EXPECT_GE(cost, objectives::CostSpec{}.divergence_penalty);
  }
}

// A controller whose state turns non-finite mid-flight (an observer overflowing, a NaN
// measurement fed through): from period `at` on, its commands carry NaN in the tilt command
// the position loop hands the attitude loop, as a poisoned state would give.
template <class Cascade>
struct PoisonedAt {
  const Cascade& inner;
  int at;
  struct State {
    decltype(std::declval<const Cascade&>().initial_state(std::declval<control::Measurement<double>>())) inner;
    int k = 0;
  };
  State initial_state(const control::Measurement<double>& y) const { return {inner.initial_state(y), 0}; }
  control::CascadeCommand<double> step(State& s, const control::Measurement<double>& y,
                                       const control::Setpoint<double>& sp) const {
    control::CascadeCommand<double> c = inner.step(s.inner, y, sp);
    if (s.k++ >= at) c.ux = std::numeric_limits<double>::quiet_NaN();
    return c;
  }
};

// Counts the periods a trace would hold and whether any of them had a non-finite number.
struct FiniteRowsRecorder {
  int rows = 0;
  bool all_finite = true;
  template <class Record>
  void record(const Record& r) {
    ++rows;
    for (double v : r.state) all_finite &= std::isfinite(v);
    for (double v : r.command.U) all_finite &= std::isfinite(v);
    all_finite &= std::isfinite(r.command.ux) && std::isfinite(r.command.uy);
    for (double v : r.rotor_speeds) all_finite &= std::isfinite(v);
  }
};

TEST(NumericSafety, AControllerWhoseCommandsTurnNonFiniteEndsTheFlightThereAsDivergedWithNoNonFiniteRow) {
  const config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_hover_noise.json"));
  const simulation::PreparedScenario prepared = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  const auto cascade = objectives::make_ladrc_cascade(loaded.plant, config::hand_picked_gains().ladrc);
  const int at = 250;
  FiniteRowsRecorder recorder;
  const simulation::RolloutMetrics m = simulation::fly(prepared, PoisonedAt<decltype(cascade)>{cascade, at}, recorder);
  ASSERT_TRUE(m.diverged);
  EXPECT_EQ(m.reason, simulation::DivergenceReason::kNonFinite);
  EXPECT_EQ(m.steps, at);
  EXPECT_NEAR(m.flown_time, at * loaded.plant.sample_time, 1e-9);
  EXPECT_EQ(recorder.rows, at) << "the poisoned period is not flown, nor recorded";
  EXPECT_TRUE(recorder.all_finite);
  EXPECT_TRUE(std::isfinite(objectives::rollout_cost(objectives::CostSpec{}, m)));
}

// Every corner of the stage's box (the optimiser's walls, where particles pile up with
// "clamp"), and points far outside it, cost a finite number in the batch evaluator.
TEST(NumericSafety, StageObjectiveGivesFiniteCostsAtEveryCornerOfTheBoxAndFarOutsideIt) {
  const config::Job job = quick_job();
  for (const config::StageSpec& stage : job.stages) {
    if (stage.name != "altitude" && stage.name != "yaw") continue;  // 6 and 3 dimensions: 64 + 8 corners
    const auto objective = tuning::make_stage_objective(job, stage, job.initial_gains, 2);
    const optimizer::BoxScaling box = tuning::stage_box(stage);
    const std::size_t d = box.dim();
    const std::size_t corners = std::size_t{1} << d;
    Eigen::MatrixXd points(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(corners + 2 * d));
    for (std::size_t c = 0; c < corners; ++c) {
      for (std::size_t i = 0; i < d; ++i)
        points(Eigen::Index(i), Eigen::Index(c)) = (c >> i) & 1 ? box.upper()[i] : box.lower()[i];
    }
    // One dimension at a time pushed to 1e-6 and to 1e6, the others mid-box.
    for (std::size_t i = 0; i < d; ++i) {
      for (int s = 0; s < 2; ++s) {
        const Eigen::Index col = Eigen::Index(corners + 2 * i + std::size_t(s));
        for (std::size_t k = 0; k < d; ++k) points(Eigen::Index(k), col) = std::sqrt(box.lower()[k] * box.upper()[k]);
        points(Eigen::Index(i), col) = s == 0 ? 1e-6 : 1e6;
      }
    }
    std::vector<double> costs(static_cast<std::size_t>(points.cols()), std::nan(""));
    objective->evaluate(points, costs);
    for (std::size_t j = 0; j < costs.size(); ++j) {
      EXPECT_TRUE(std::isfinite(costs[j]))
          << stage.name << " point " << j << ": " << points.col(Eigen::Index(j)).transpose();
      EXPECT_GE(costs[j], 0.0);
    }
  }
}

// An optimiser let loose on a box from 1e-6 to 1e6 in every gain only ever receives finite
// costs (the problem's objective is the batch function it is handed).
TEST(NumericSafety, OptimiserOnAHugeBoxNeverReceivesNanOrInf) {
  const config::Job job = quick_job();
  config::StageSpec stage = job.stages.back();  // yaw: psi alone, the cheapest stage
  for (auto& boxes : stage.boxes) {
    for (config::ParameterBox& b : boxes) b = {1e-6, 1e6, optimizer::Scaling::kLog};
  }
  const auto objective = tuning::make_stage_objective(job, stage, job.initial_gains, 2);
  std::size_t seen = 0, non_finite = 0;
  const optimizer::Problem problem(tuning::stage_box(stage),
                                   [&](const Eigen::MatrixXd& points, std::span<double> costs) {
                                     objective->evaluate(points, costs);
                                     for (double c : costs) {
                                       ++seen;
                                       non_finite += !std::isfinite(c);
                                     }
                                   });
  optimizer::OptimizerOptions options = stage.optimizer;
  options.stop.budget = 240;
  options.pso.bounds = optimizer::BoundHandling::kClamp;  // particles pile up on the walls
  const optimizer::Summary summary = optimizer::minimize(problem, options);
  EXPECT_GT(seen, 100u);
  EXPECT_EQ(non_finite, 0u);
  EXPECT_TRUE(std::isfinite(summary.best_cost));
}

}  // namespace
}  // namespace ladrc
