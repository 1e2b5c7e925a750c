// The rollout cost (objectives/cost.cpp): which integral each criterion scores.

#include <gtest/gtest.h>

#include "objectives/cost.hpp"

namespace ladrc {
namespace {

using objectives::Criterion;

TEST(Cost, ScoresTheIntegralItsCriterionNames) {
  simulation::RolloutMetrics m;
  simulation::ChannelMetrics& z = m.channels[static_cast<int>(simulation::Channel::kZ)];
  z.tracked = true;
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

}  // namespace
}  // namespace ladrc
