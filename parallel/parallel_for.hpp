#pragma once
// The project's one parallel loop. Every OpenMP loop of the tuner (the optimiser's batch
// evaluator, a stage's rollouts, the regression guard's flights, the fault sweep) is this
// function, so that two promises are kept in one place:
//
//   - Exceptions never cross the OpenMP region: a throw out of a parallel region ends the
//     program (std::terminate). Each index's call is wrapped; every index runs, failing or
//     not (no early exit: which indices ran must not depend on thread timing either).
//   - What the user sees does not depend on the thread count: after the loop, the exception
//     of the LOWEST failing index is rethrown, not the first in time. The results themselves
//     are the caller's to make independent of the threads (each index writes its own slot,
//     reductions run serially in index order after the loop).
//
// Scheduling is dynamic, one index at a time: rollouts stop early on divergence, so the
// indices of one loop cost very different amounts and a static split would leave threads idle.
// Tested in tests/parallel_for_test.cpp.

#include <algorithm>
#include <cstddef>
#include <exception>

#include <omp.h>

namespace ladrc::parallel {

// The threads a loop asked to run on `requested` threads uses: `requested` when > 0, else
// OpenMP's default (omp_get_max_threads(): OMP_NUM_THREADS, else every core).
inline int thread_count(int requested) { return requested > 0 ? requested : omp_get_max_threads(); }

// Calls body(i) exactly once for every i in [0, count), on up to thread_count(threads)
// OpenMP threads (never more than count), and rethrows the exception of the lowest failing
// index after every index has run. With one index or one thread it runs on the calling
// thread, without waking a thread team (for one NLopt point or line-search trial the team
// costs more than the point). `body` must be safe to call concurrently for distinct indices.
template <class Body>
void parallel_for(std::size_t count, int threads, Body&& body) {
  std::exception_ptr failure;
  std::size_t failed_index = count;
  const auto team = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(thread_count(threads)), count));
  if (team <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      try {
        body(i);
      } catch (...) {
        if (!failure) failure = std::current_exception();
      }
    }
  } else {
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
    for (std::size_t i = 0; i < count; ++i) {
      try {
        body(i);
      } catch (...) {
#pragma omp critical(ladrc_parallel_for_failure)
        if (i < failed_index) {
          failed_index = i;
          failure = std::current_exception();
        }
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ladrc::parallel
