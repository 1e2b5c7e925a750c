#pragma once
// Point-to-point messages on MPI_COMM_WORLD that never wait without a way out.
//
// A rank that dies or hangs must not freeze the others in a blocking MPI call: every wait
// here polls (MPI_Test, MPI_Improbe) with short, growing sleeps — which also keeps idle
// ranks off the CPU when ranks share cores — calls back between polls (the caller checks
// for a stop request there and may throw), and gives up with RankLost after a timeout.

#include <mpi.h>

#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "distributed/packet.hpp"

namespace ladrc::distributed {

// A peer did not answer in time, or MPI reported an error talking to it.
class RankLost : public std::runtime_error {
 public:
  RankLost(int rank, const std::string& what) : std::runtime_error(what), rank_(rank) {}
  int rank() const { return rank_; }

 private:
  int rank_;
};

struct Envelope {
  int source = -1;
  int tag = -1;
  Packet body;
};

using Clock = std::chrono::steady_clock;

// Paces a polling loop: for the first millisecond it polls back to back, yielding the core
// between polls (an answer is usually microseconds away, and a sleep of any length costs a
// wake-up that takes 0.1-1 ms on a loaded machine, on both sides of every round trip);
// after that it sleeps 50 us doubling to 1 ms, so that a rank waiting for long (rank 0 in
// serial work between stages) costs next to no CPU.
class Backoff {
 public:
  void reset() { started_ = false; }
  void pause();

 private:
  bool started_ = false;
  std::chrono::steady_clock::time_point since_{};
  int sleeps_ = 0;
};

class Link {
 public:
  // timeout_seconds > 0: how long a send may stay incomplete, and the default wait for an
  // answer. Requires an initialised MPI (MpiRuntime).
  explicit Link(double timeout_seconds);
  ~Link();
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  double timeout_seconds() const { return timeout_; }

  // Starts sending `body` to `to` (MPI_Isend) and returns; the bytes are kept until it
  // completes. Messages between two ranks with one tag arrive in the order posted.
  void post(int to, int tag, Packet body);
  // Completes the sends that can be; throws RankLost for one pending past the timeout.
  void progress();
  // Waits until every posted send has completed (or throws RankLost).
  void flush(const std::function<void()>& while_waiting = {});

  // A waiting message from `source` (kAnySource: any rank), without blocking.
  static constexpr int kAnySource = MPI_ANY_SOURCE;
  std::optional<Envelope> try_receive(int source = kAnySource);
  // Waits for a message from `source`. timeout_seconds <= 0 waits without limit (a worker
  // waiting for rank 0, which may run serial work for a long time between batches).
  Envelope receive(int source, double timeout_seconds, const std::function<void()>& while_waiting = {});

 private:
  struct PendingSend {
    int to;
    MPI_Request request;
    std::vector<std::byte> bytes;
    Clock::time_point posted;
  };

  double timeout_;
  int rank_ = 0;
  int size_ = 1;
  std::vector<PendingSend> pending_;
};

}  // namespace ladrc::distributed
