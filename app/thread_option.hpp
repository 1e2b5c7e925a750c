#pragma once
// The bound on --threads in every subcommand. Thread counts far above the cores only cost
// memory (tune --threads 100000 crashed, each OpenMP thread taking its stack); 1024 is the
// bound a job's own "threads" has (docs/jobs.md).

#include <string>

#include "config/input_error.hpp"

namespace ladrc::app {

inline constexpr long long kMaxThreads = 1024;

// Throws InputError naming the option unless 0 <= threads <= kMaxThreads.
inline void check_threads(long long threads, const std::string& option = "--threads") {
  if (threads < 0 || threads > kMaxThreads)
    throw config::InputError(option + ": must be an integer in [0, " + std::to_string(kMaxThreads) +
                             "] (0: every core), got " + std::to_string(threads));
}

}  // namespace ladrc::app
