// The rollout cost (objectives/cost.cpp): which integral each criterion scores, and the
// optional penalty terms as their hand-computed weighted sum.

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "objectives/cost.hpp"

namespace ladrc {
namespace {

using objectives::Criterion;

// Metrics of a flight that tracks z alone; its z channel to fill in.
simulation::ChannelMetrics& track_z_only(simulation::RolloutMetrics& m) {
  simulation::ChannelMetrics& z = m.channels[static_cast<int>(simulation::Channel::kZ)];
  z.tracked = true;
  return z;
}

TEST(Cost, ScoresTheIntegralItsCriterionNames) {
  simulation::RolloutMetrics m;
  simulation::ChannelMetrics& z = track_z_only(m);
  z.iae = 1.0;
  z.ise = 2.0;
  z.itae = 4.0;
  z.itse = 8.0;
  objectives::CostSpec spec;
  spec.weights.fill(0.0);
  spec.weights[static_cast<int>(simulation::Channel::kZ)] = 0.5;
  // Distinct powers of two: any other integral, or a sum of several, gives another value.
  for (auto [criterion, integral] : {std::pair{Criterion::kIae, 1.0}, std::pair{Criterion::kIse, 2.0},
                                     std::pair{Criterion::kItae, 4.0}, std::pair{Criterion::kItse, 8.0}}) {
    spec.criterion = criterion;
    EXPECT_EQ(objectives::rollout_cost(spec, m), 0.5 * integral) << objectives::criterion_name(criterion);
  }
}

TEST(Cost, AddsTheSmoothnessAndTiltTermsToTheCriterionAsTheirWeightedSum) {
  simulation::RolloutMetrics m;
  simulation::ChannelMetrics& z = track_z_only(m);
  z.itae = 4.0;
  m.rotor_rate_rms = 50.0;
  m.hover_rotor_speed = 400.0;
  m.tilt_excess = 0.25;
  m.saturation_fraction = 0.5;
  objectives::CostSpec spec;
  spec.weights.fill(0.0);
  spec.weights[static_cast<int>(simulation::Channel::kZ)] = 1.0;
  spec.saturation_weight = 2.0;
  spec.smoothness_weight = 8.0;
  spec.tilt_weight = 16.0;
  // 4 + 2 * 0.5 + 8 * 50 / 400 + 16 * 0.25: every term exact in binary.
  EXPECT_EQ(objectives::rollout_cost(spec, m), 4.0 + 1.0 + 1.0 + 4.0);
}

TEST(Cost, SmoothnessOverSomeAxesScoresTheRootSumOfSquaresOfTheirParts) {
  simulation::RolloutMetrics m;
  simulation::ChannelMetrics& z = track_z_only(m);
  z.itae = 1.0;
  m.rotor_rate_rms = 13.0;  // what all four axes would score: sqrt(3^2 + 4^2 + 12^2)
  m.rotor_rate_rms_by_axis = {3.0, 4.0, 12.0, 0.0};
  m.hover_rotor_speed = 2.0;
  objectives::CostSpec spec;
  spec.weights.fill(0.0);
  spec.weights[static_cast<int>(simulation::Channel::kZ)] = 1.0;
  spec.smoothness_weight = 1.0;
  EXPECT_EQ(objectives::rollout_cost(spec, m), 1.0 + 13.0 / 2.0);
  spec.smoothness_axes = {true, true, false, false};  // sqrt(9 + 16) = 5
  EXPECT_EQ(objectives::rollout_cost(spec, m), 1.0 + 5.0 / 2.0);
  spec.smoothness_axes = {false, false, true, false};
  EXPECT_EQ(objectives::rollout_cost(spec, m), 1.0 + 12.0 / 2.0);
}

TEST(Cost, ValidateRefusesSmoothnessOverNoAxis) {
  objectives::CostSpec spec;
  spec.smoothness_axes = {false, false, false, false};
  const std::vector<std::string> errors = spec.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("smoothness_axes: ", 0), 0u) << errors[0];
}

TEST(Cost, UnweightedSmoothnessAndTiltLeaveTheCostUnchanged) {
  simulation::RolloutMetrics m;
  simulation::ChannelMetrics& z = track_z_only(m);
  z.itae = 3.0;
  m.rotor_rate_rms = 123.0;
  m.hover_rotor_speed = 0.0;  // would divide by zero if the unweighted term were computed
  m.tilt_excess = 7.0;
  EXPECT_EQ(objectives::rollout_cost(objectives::CostSpec{}, m), 3.0);
}

TEST(Cost, ValidateNamesANegativeOrNonFiniteSmoothnessOrTiltWeight) {
  objectives::CostSpec spec;
  spec.smoothness_weight = -1.0;
  spec.tilt_weight = std::numeric_limits<double>::infinity();
  const std::vector<std::string> errors = spec.validate();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].rfind("smoothness_weight: must be a finite weight >= 0, got -1", 0), 0u) << errors[0];
  EXPECT_EQ(errors[1].rfind("tilt_weight: must be a finite weight >= 0, got inf", 0), 0u) << errors[1];
}

}  // namespace
}  // namespace ladrc
