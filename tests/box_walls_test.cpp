// Tuned gains on the walls of their boxes (tuning/box_walls.hpp): found in the box's search
// scale, only for stages that kept their optimum, and shown in table.md and metrics.json.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "config/job_loader.hpp"
#include "test_support.hpp"
#include "tuning/box_walls.hpp"
#include "tuning/stage_setup.hpp"
#include "tuning/tune_outputs.hpp"

namespace ladrc::tuning {
namespace {

using namespace ladrc::testing;
using objectives::GainField;

config::Job quick_job() {
  return config::parse_job(read_text(source_path("configs/quick.json")), "quick.json", source_path("configs"));
}

// An outcome whose first stage kept `gains` as its optimum: enough for the wall check, which
// reads the stages' gains and the job's boxes only.
TuneOutcome first_stage_kept(const config::Job& job, const objectives::LadrcGainSet& gains, bool improved = true) {
  TuneOutcome outcome;
  StageOutcome stage;
  stage.name = job.stages.front().name;
  stage.loops = job.stages.front().loops;
  stage.before = job.initial_gains;
  stage.after = gains;
  stage.improved = improved;
  outcome.stages.push_back(stage);
  outcome.gains = gains;
  return outcome;
}

// The value at `position` of dimension `i` of the first stage's box, in its search scale.
double at_position(const config::Job& job, std::size_t i, double position) {
  const optimizer::BoxScaling box = stage_box(job.stages.front());
  Eigen::VectorXd unit = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(box.dim()), 0.5);
  unit[static_cast<Eigen::Index>(i)] = position;
  return box.to_user(unit)[static_cast<Eigen::Index>(i)];
}

// The first stage's gains all in the middle of their boxes, then `set` applied.
template <class Set>
objectives::LadrcGainSet mid_box_gains(const config::Job& job, Set&& set) {
  objectives::LadrcGainSet gains = job.initial_gains;
  std::size_t i = 0;
  for (control::Loop l : job.stages.front().loops) {
    auto& g = gains[control::loop_index(l)];
    g.b0 = at_position(job, i++, 0.5);
    g.w0 = at_position(job, i++, 0.5);
    g.wc = at_position(job, i++, 0.5);
  }
  set(gains);
  return gains;
}

TEST(BoxWalls, GainsInsideTheirBoxesAreNotReported) {
  const config::Job job = quick_job();
  const TuneOutcome outcome = first_stage_kept(job, mid_box_gains(job, [](auto&) {}));
  EXPECT_TRUE(gains_at_walls(job, outcome).empty());
}

TEST(BoxWalls, GainWithinOnePercentOfAnEdgeInTheSearchScaleIsReportedWithItsWall) {
  const config::Job job = quick_job();
  const control::Loop first = job.stages.front().loops.front();
  const control::Loop second = job.stages.front().loops.at(1);
  const TuneOutcome outcome = first_stage_kept(job, mid_box_gains(job, [&](objectives::LadrcGainSet& g) {
                                                 g[control::loop_index(first)].w0 = at_position(job, 1, 0.004);
                                                 g[control::loop_index(second)].wc = at_position(job, 5, 0.995);
                                               }));
  const std::vector<GainAtWall> walls = gains_at_walls(job, outcome);
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[0].loop, first);
  EXPECT_EQ(walls[0].field, GainField::kW0);
  EXPECT_FALSE(walls[0].upper_wall);
  EXPECT_NEAR(walls[0].position, 0.004, 1e-12);
  EXPECT_EQ(walls[1].loop, second);
  EXPECT_EQ(walls[1].field, GainField::kWc);
  EXPECT_TRUE(walls[1].upper_wall);
  EXPECT_NEAR(walls[1].position, 0.995, 1e-12);
  EXPECT_NE(describe(walls[1]).find("upper wall"), std::string::npos) << describe(walls[1]);
}

TEST(BoxWalls, WallsAreMeasuredInTheLogScaleOfALogScaledBox) {
  const config::Job job = quick_job();
  const optimizer::BoxScaling box = stage_box(job.stages.front());
  ASSERT_EQ(box.scaling()[1], optimizer::Scaling::kLog) << "the default boxes are log-scaled";
  // 2 % of the way up in log scale is well inside by the rule, although it is far below 1 %
  // of the box's linear width.
  const double value = at_position(job, 1, 0.02);
  ASSERT_LT((value - box.lower()[1]) / (box.upper()[1] - box.lower()[1]), 0.01);
  const control::Loop first = job.stages.front().loops.front();
  const TuneOutcome outcome = first_stage_kept(
      job, mid_box_gains(job, [&](objectives::LadrcGainSet& g) { g[control::loop_index(first)].w0 = value; }));
  EXPECT_TRUE(gains_at_walls(job, outcome).empty());
}

TEST(BoxWalls, StageThatKeptItsEntryGainsIsNotChecked) {
  const config::Job job = quick_job();
  const control::Loop first = job.stages.front().loops.front();
  const TuneOutcome outcome = first_stage_kept(
      job,
      mid_box_gains(job,
                    [&](objectives::LadrcGainSet& g) { g[control::loop_index(first)].w0 = at_position(job, 1, 0.0); }),
      /*improved=*/false);
  EXPECT_TRUE(gains_at_walls(job, outcome).empty());
}

TEST(BoxWalls, TableMarksTheWallGainAndMetricsListIt) {
  const config::Job job = quick_job();
  const control::Loop first = job.stages.front().loops.front();
  const TuneOutcome outcome = first_stage_kept(job, mid_box_gains(job, [&](objectives::LadrcGainSet& g) {
                                                 g[control::loop_index(first)].b0 = at_position(job, 0, 1.0);
                                               }));
  const std::string table = table_markdown(job, outcome);
  EXPECT_NE(table.find(" † |"), std::string::npos) << table;
  EXPECT_NE(table.find("\n† On a wall of its search box"), std::string::npos) << table;
  const nlohmann::json metrics = metrics_json(job, outcome);
  ASSERT_EQ(metrics["at_bound"].size(), 1u) << metrics["at_bound"].dump();
  const nlohmann::json& entry = metrics["at_bound"][0];
  EXPECT_EQ(entry["stage"], job.stages.front().name);
  EXPECT_EQ(entry["loop"], control::loop_name(first));
  EXPECT_EQ(entry["gain"], "b0");
  EXPECT_EQ(entry["wall"], "upper");
  EXPECT_DOUBLE_EQ(entry["position"].get<double>(), 1.0);
}

TEST(BoxWalls, TableWithoutWallsHasNoFootnote) {
  const config::Job job = quick_job();
  const TuneOutcome outcome = first_stage_kept(job, mid_box_gains(job, [](auto&) {}));
  EXPECT_EQ(table_markdown(job, outcome).find("†"), std::string::npos);
  EXPECT_TRUE(metrics_json(job, outcome)["at_bound"].empty());
}

}  // namespace
}  // namespace ladrc::tuning
