#include "simulation/noise_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ladrc::objectives {
namespace {

std::array<double, plant::kStateSize> unit_scale() {
  std::array<double, plant::kStateSize> s;
  s.fill(1.0);
  return s;
}

TEST(NoiseTable, SamplesHaveTheRequestedSigma) {
  simulation::NoiseSpec spec;
  spec.level = 0.05;
  auto scale = unit_scale();
  scale[plant::kX] = 2.0;
  const int n = 40000;
  const simulation::NoiseTable table(spec, scale, simulation::hash_name("s"), simulation::RolloutPurpose::kEvaluation,
                                     n);
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    sum += table.at(k)[plant::kX];
    sum2 += table.at(k)[plant::kX] * table.at(k)[plant::kX];
  }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  // sigma = 0.05 * 2; the standard error of the estimate is sigma / sqrt(2n) = 0.00035.
  EXPECT_NEAR(sigma, 0.1, 0.002);
  EXPECT_NEAR(mean, 0.0, 0.002);
}

TEST(NoiseTable, RealisationIsAPureFunctionOfItsKey) {
  simulation::NoiseSpec spec;
  spec.level = 0.05;
  spec.seed = 7;
  const simulation::NoiseTable a(spec, unit_scale(), simulation::hash_name("hover"),
                                 simulation::RolloutPurpose::kEvaluation, 100);
  const simulation::NoiseTable b(spec, unit_scale(), simulation::hash_name("hover"),
                                 simulation::RolloutPurpose::kEvaluation, 100);
  const simulation::NoiseTable other_scenario(spec, unit_scale(), simulation::hash_name("ellipse"),
                                              simulation::RolloutPurpose::kEvaluation, 100);
  const simulation::NoiseTable other_purpose(spec, unit_scale(), simulation::hash_name("hover"),
                                             simulation::RolloutPurpose::kValidation, 100);
  EXPECT_EQ(a.at(50)[3], b.at(50)[3]);
  EXPECT_NE(a.at(50)[3], other_scenario.at(50)[3]);
  EXPECT_NE(a.at(50)[3], other_purpose.at(50)[3]);
  // Signals get independent streams.
  EXPECT_NE(a.at(50)[3], a.at(50)[4]);
}

TEST(NoiseTable, SignalsNotListedStayClean) {
  simulation::NoiseSpec spec;
  spec.level = 0.05;
  spec.applies.fill(false);
  spec.applies[plant::kPsi] = true;
  const simulation::NoiseTable t(spec, unit_scale(), 1, simulation::RolloutPurpose::kEvaluation, 10);
  EXPECT_EQ(t.at(3)[plant::kPhi], 0.0);
  EXPECT_NE(t.at(3)[plant::kPsi], 0.0);
}

}  // namespace
}  // namespace ladrc::objectives
