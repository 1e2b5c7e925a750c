// parallel::parallel_for, the one OpenMP loop of the project: every index runs once, the
// exception reported is the lowest failing index's whatever the thread count and timing,
// and no exception leaves the OpenMP region (one that did would end this test binary).

#include <omp.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "parallel/parallel_for.hpp"

namespace ladrc::parallel {
namespace {

TEST(ParallelFor, EveryIndexRunsExactlyOnceOnOneAndTwoThreads) {
  for (int threads : {1, 2, 0}) {
    for (std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(1000)}) {
      std::vector<std::atomic<int>> runs(count);
      parallel_for(count, threads, [&](std::size_t i) { ++runs[i]; });
      for (std::size_t i = 0; i < count; ++i)
        EXPECT_EQ(runs[i].load(), 1) << "index " << i << " of " << count << " on " << threads << " threads";
    }
  }
}

TEST(ParallelFor, RethrowsTheLowestFailingIndexNotTheFirstInTimeOnOneAndTwoThreads) {
  for (int threads : {1, 2}) {
    std::atomic<int> calls{0};
    try {
      parallel_for(64, threads, [&](std::size_t i) {
        ++calls;
        // Index 3 fails last in time: on two threads the other thread reaches 40 and 50
        // and throws while index 3 still sleeps.
        if (i == 3) {
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          throw std::runtime_error("index 3");
        }
        if (i == 40 || i == 50) throw std::runtime_error("index " + std::to_string(i));
      });
      FAIL() << "expected an exception on " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "index 3") << threads << " threads";
    }
    EXPECT_EQ(calls.load(), 64) << "every index still runs after a failure, on " << threads << " threads";
  }
}

TEST(ParallelFor, NoExceptionOfAnyTypeEscapesTheRegionWhenEveryIndexThrows) {
  // An int is no std::exception: it must come back all the same, as the lowest index's.
  try {
    parallel_for(100, 2, [](std::size_t i) { throw static_cast<int>(i); });
    FAIL() << "expected an exception";
  } catch (int index) {
    EXPECT_EQ(index, 0);
  }
  // A loop inside a loop's body: the inner failure reaches the outer loop as a failure of
  // that index, and the outer rethrows its own lowest.
  try {
    parallel_for(4, 2, [](std::size_t outer) {
      parallel_for(8, 2, [outer](std::size_t inner) {
        if (outer >= 2 && inner >= 5) throw std::out_of_range(std::to_string(outer) + "/" + std::to_string(inner));
      });
    });
    FAIL() << "expected an exception";
  } catch (const std::out_of_range& e) {
    EXPECT_EQ(std::string(e.what()), "2/5");
  }
}

TEST(ParallelFor, OneIndexRunsOnTheCallingThreadAndATeamNeverOutnumbersTheIndices) {
  bool in_parallel = true;
  parallel_for(1, 2, [&](std::size_t) { in_parallel = omp_in_parallel() != 0; });
  EXPECT_FALSE(in_parallel);
  std::atomic<int> largest_team{0};
  parallel_for(2, 8, [&](std::size_t) {
    const int team = omp_get_num_threads();
    int seen = largest_team.load();
    while (team > seen && !largest_team.compare_exchange_weak(seen, team)) {
    }
  });
  EXPECT_EQ(largest_team.load(), 2);
}

TEST(ParallelFor, ThreadCountZeroMeansOpenMpsDefault) {
  EXPECT_EQ(thread_count(3), 3);
  EXPECT_EQ(thread_count(0), omp_get_max_threads());
  EXPECT_EQ(thread_count(-1), omp_get_max_threads());
}

}  // namespace
}  // namespace ladrc::parallel
