// The cost of spreading a batch over MPI ranks, for docs/distributed.md's speed-up model:
//   mpirun -np K build/bin/ladrc_mpi_farm_bench [--items P] [--batches B] [--item-us U]
// Rank 0 times (1) a round trip of one small message to each worker, and (2) B batches of
// P items run through distributed::Farm as `tune` runs a batch (16 x 9 doubles of points
// to each worker with its first chunk, then guided chunks), each item a busy wait of U
// microseconds of CPU time standing in for a rollout. With U = 0 the batch time is the
// communication cost per batch; with U > 0 it can be set against the model
//   T_batch = ceil(P / K) * U + c(K)   (one thread per rank).
// A plain program, not a Google Benchmark: it must run under mpirun, as every rank.

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

#include "distributed/link.hpp"
#include "distributed/mpi_runtime.hpp"
#include "distributed/work_farm.hpp"

namespace {

namespace dist = ladrc::distributed;
using Clock = std::chrono::steady_clock;

double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

// Burns `microseconds` of this thread's CPU time, as a rollout does: on a shared machine it
// takes longer in wall time, like the real thing.
void busy_wait(double microseconds) {
  const double end = thread_cpu_us() + microseconds;
  while (thread_cpu_us() < end) {
  }
}

class SpinHandler final : public dist::FarmHandler {
 public:
  explicit SpinHandler(double item_us) : item_us_(item_us) {}
  // Every command is answered with the number of items computed so far.
  std::optional<dist::Packet> command(dist::Packet&) override { return dist::Packet().put_u64(computed_); }
  void compute(std::uint64_t, std::size_t first, std::size_t last, std::span<double> out) override {
    for (std::size_t i = first; i < last; ++i) {
      busy_wait(item_us_);
      out[i - first] = static_cast<double>(i);
    }
    computed_ += last - first;
  }

 private:
  double item_us_;
  std::uint64_t computed_ = 0;
};

double option(int argc, char** argv, const char* name, double fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], name) == 0) return std::atof(argv[i + 1]);
  }
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const auto items = static_cast<std::size_t>(option(argc, argv, "--items", 32));
  const auto batches = static_cast<int>(option(argc, argv, "--batches", 2000));
  const double item_us = option(argc, argv, "--item-us", 0.0);
  dist::MpiRuntime runtime;
  dist::Link link(60.0);
  std::vector<dist::FarmWorker> workers;
  for (int r = 1; r < runtime.size(); ++r) workers.push_back({r, 1});
  dist::Farm farm(link, workers);
  if (runtime.rank() != 0) {
    SpinHandler handler(item_us);
    dist::serve(link, handler);
    return 0;
  }

  // (1) Round trips: a command each worker answers at once.
  std::vector<double> round_trips;
  const dist::Packet ping = dist::Packet().put_u64(0);
  for (int i = 0; i < 2000 && !workers.empty(); ++i) {
    const auto start = Clock::now();
    farm.command_all(ping, true);
    round_trips.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  std::sort(round_trips.begin(), round_trips.end());

  // (2) Batches as `tune` sends them.
  std::vector<double> points(16 * 9, 1.0), results(items);
  dist::Packet batch;
  batch.put_u64(3).put_f64s(points);
  const auto start = Clock::now();
  for (int b = 0; b < batches; ++b) {
    farm.run(static_cast<std::uint64_t>(b), &batch, results, 1,
             [&](std::size_t first, std::size_t last, std::span<double> out) {
               for (std::size_t i = first; i < last; ++i) {
                 busy_wait(item_us);
                 out[i - first] = static_cast<double>(i);
               }
             });
    for (std::size_t i = 0; i < items; ++i) {
      if (results[i] != static_cast<double>(i)) {
        std::fprintf(stderr, "item %zu came back wrong\n", i);
        return 1;
      }
    }
  }
  const double per_batch_us = std::chrono::duration<double, std::micro>(Clock::now() - start).count() / batches;
  const double ideal_us = std::ceil(static_cast<double>(items) / runtime.size()) * item_us;
  std::printf("ranks %d, items %zu, item %.1f us, batches %d\n", runtime.size(), items, item_us, batches);
  if (!round_trips.empty()) {
    std::printf("round trip to every worker: median %.1f us, 90th percentile %.1f us\n",
                round_trips[round_trips.size() / 2], round_trips[round_trips.size() * 9 / 10]);
  }
  std::printf("batch: %.1f us, of which ceil(P/K) * item = %.1f us, the rest %.1f us\n", per_batch_us, ideal_us,
              per_batch_us - ideal_us);
  if (!workers.empty()) {
    // Counts include the round trips' zero items and chunks rank 0 took over (computed twice).
    std::vector<dist::Packet> counts = farm.command_all(dist::Packet().put_u64(0), true);
    std::printf("items computed by rank 1..%d:", runtime.size() - 1);
    for (dist::Packet& c : counts)
      std::printf(" %.1f%%", 100.0 * static_cast<double>(c.u64()) / (static_cast<double>(items) * batches));
    std::printf(" of %zu\n", items * static_cast<std::size_t>(batches));
    std::printf("chunks rank 0 took over from a worker: %zu, of which the worker's copy was checked: %zu\n",
                farm.chunks_taken_over(), farm.chunks_confirmed());
  }
  farm.shutdown();
  return 0;
}
