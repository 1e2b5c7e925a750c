// RandomStream: counter-keyed streams, the basis of thread-count-independent results.

#include <set>

#include <gtest/gtest.h>

#include "optimizer/random_stream.hpp"

namespace ladrc::optimizer {
namespace {

TEST(RandomStream, RepeatsExactlyWhenKeyIsTheSame) {
  RandomStream a(42, 7, 3, StreamPurpose::kVelocityUpdate);
  RandomStream b(42, 7, 3, StreamPurpose::kVelocityUpdate);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next(), b.next());
}

TEST(RandomStream, DiffersWhenAnyKeyWordChanges) {
  std::set<std::uint64_t> firsts;
  firsts.insert(RandomStream(1, 0, 0, StreamPurpose::kSwarmInit).next());
  firsts.insert(RandomStream(2, 0, 0, StreamPurpose::kSwarmInit).next());
  firsts.insert(RandomStream(1, 1, 0, StreamPurpose::kSwarmInit).next());
  firsts.insert(RandomStream(1, 0, 1, StreamPurpose::kSwarmInit).next());
  firsts.insert(RandomStream(1, 0, 0, StreamPurpose::kVelocityUpdate).next());
  // Swapping iteration and index must not collide either.
  firsts.insert(RandomStream(1, 2, 3, StreamPurpose::kSwarmInit).next());
  firsts.insert(RandomStream(1, 3, 2, StreamPurpose::kSwarmInit).next());
  EXPECT_EQ(firsts.size(), 7u);
}

TEST(RandomStream, IsUniformOnUnitIntervalWhenDrawnManyTimes) {
  RandomStream rng(3, 0, 0, StreamPurpose::kMultiStart);
  const int n = 100000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  // Mean 1/2 and variance 1/12; standard errors are about 1e-3 and 3e-4.
  EXPECT_NEAR(sum / n, 0.5, 5e-3);
  EXPECT_NEAR(sum_sq / n - (sum / n) * (sum / n), 1.0 / 12.0, 2e-3);
}

}  // namespace
}  // namespace ladrc::optimizer
