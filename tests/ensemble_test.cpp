#include "objectives/ensemble.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ladrc::objectives {
namespace {

TEST(Ensemble, MeanIsWeighted) {
  const std::vector<double> costs{1.0, 4.0}, weights{3.0, 1.0};
  EXPECT_DOUBLE_EQ(aggregate_costs({Aggregate::kMean}, costs, weights), (3.0 + 4.0) / 4.0);
}

TEST(Ensemble, WorstIsTheLargestCost) {
  const std::vector<double> costs{1.0, 7.0, 4.0}, weights{1.0, 0.1, 1.0};
  EXPECT_EQ(aggregate_costs({Aggregate::kWorst}, costs, weights), 7.0);
}

TEST(Ensemble, CvarAveragesTheWorstFractionOfTheWeight) {
  const std::vector<double> costs{1.0, 2.0, 3.0, 4.0}, weights{1.0, 1.0, 1.0, 1.0};
  EXPECT_DOUBLE_EQ(aggregate_costs({Aggregate::kCvar, 0.5}, costs, weights), 3.5);
  EXPECT_DOUBLE_EQ(aggregate_costs({Aggregate::kCvar, 0.25}, costs, weights), 4.0);
  EXPECT_DOUBLE_EQ(aggregate_costs({Aggregate::kCvar, 1.0}, costs, weights), 2.5);  // the mean
  // A tail boundary inside a member takes part of its weight.
  EXPECT_DOUBLE_EQ(aggregate_costs({Aggregate::kCvar, 0.375}, costs, weights), (4.0 + 0.5 * 3.0) / 1.5);
}

TEST(Ensemble, ValidateRejectsAlphaOutsideTheUnitInterval) {
  EXPECT_FALSE((EnsembleSpec{Aggregate::kCvar, 0.0}.validate().empty()));
  EXPECT_FALSE((EnsembleSpec{Aggregate::kCvar, 1.5}.validate().empty()));
  EXPECT_TRUE((EnsembleSpec{Aggregate::kCvar, 1.0}.validate().empty()));
}

}  // namespace
}  // namespace ladrc::objectives
