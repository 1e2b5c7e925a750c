#pragma once
// Rank 0 hands out work to the other ranks and collects it; the other ranks serve it.
// Generic: items are indices with one double each, commands are opaque packets.
//
// Messages, all between rank 0 and one worker:
//   kCommand  0 -> w  {wants_reply, body}: for the worker's handler; answered by kReply
//                     when wanted, by kFailure whenever the handler throws (a job's setup
//                     is one, sent before the worker's first chunk of the job)
//   kChunk    0 -> w  {job, first, last}: compute items [first, last) of job
//   kResult   w -> 0  {job, first, last, values}
//   kFailure  w -> 0  {job, first, kind, message}: a command or chunk threw
//   kShutdown 0 -> w  serve() returns
//
// Dynamic load balance: items go out in chunks, in index order, to whichever rank is free.
// Chunks are guided (as OpenMP's schedule(guided)): a rank with t of the T threads in all is
// handed max(t, remaining * t / (2 T)) items, so a batch starts in a few large chunks and
// ends in small ones that even out rollouts of very different lengths (a diverging one ends
// early), with few messages. Each worker holds up to two chunks (one it computes, one
// queued, while more than one item per thread is left), so that it does not idle while
// rank 0 is busy, and rank 0 computes chunks itself
// between messages; when none are left to hand out, rank 0 takes over a chunk a worker
// holds queued (and checks the worker's copy against its own when it comes). Which rank
// computes an item never changes its value, so results do not depend on the rank count,
// the chunk sizes or the timing.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "distributed/link.hpp"
#include "distributed/packet.hpp"

namespace ladrc::distributed {

enum Tag : int { kCommand = 1, kReply = 2, kChunk = 3, kResult = 4, kFailure = 5, kShutdown = 6 };

// What a worker's handler threw, as rank 0 sees it. `kind` is the handler's classification
// (FarmHandler::failure_kind), so that the application can tell bad input from a bug.
class RemoteFailure : public std::runtime_error {
 public:
  RemoteFailure(int rank, std::uint64_t kind, const std::string& what)
      : std::runtime_error(what), rank_(rank), kind_(kind) {}
  int rank() const { return rank_; }
  std::uint64_t kind() const { return kind_; }

 private:
  int rank_;
  std::uint64_t kind_;
};

using ChunkFunction = std::function<void(std::size_t first, std::size_t last, std::span<double> out)>;
using WaitCallback = std::function<void()>;

struct FarmWorker {
  int rank = 1;
  std::size_t threads = 1;  // its share of the work and its smallest chunk
};

// Rank 0's side.
class Farm {
 public:
  Farm(Link& link, std::vector<FarmWorker> workers);
  const std::vector<FarmWorker>& workers() const { return workers_; }
  void set_threads(std::size_t worker, std::size_t threads);

  // Sends `body` to every worker. With want_replies, waits for every worker's reply (each
  // within the link's timeout) and returns them in workers() order; a worker's kFailure
  // becomes RemoteFailure. while_waiting is called between polls and may throw.
  std::vector<Packet> command_all(const Packet& body, bool want_replies, const WaitCallback& while_waiting = {});

  // Fills results[i] for every item i in [0, results.size()) of `job`: some chunks are
  // computed here by compute_local on local_threads threads, the others by the workers.
  // `setup` (if not null) is sent as a command without reply to each worker just before
  // its first chunk of the job, so that only the workers a small job reaches get it. Throws RankLost when a worker
  // holds a chunk for longer than the link's timeout, and after all items are in, the failure of the lowest-index chunk
  // that failed (the original exception for a local one), so that the error reported does not depend on timing either.
  void run(std::uint64_t job, const Packet* setup, std::span<double> results, std::size_t local_threads,
           const ChunkFunction& compute_local, const WaitCallback& while_waiting = {});

  // kShutdown to every worker; waits until the messages left.
  void shutdown();

  // Chunks this rank took over from a worker so far, and those the worker's copy confirmed.
  std::size_t chunks_taken_over() const { return taken_over_; }
  std::size_t chunks_confirmed() const { return confirmed_; }

 private:
  std::size_t worker_index(int rank) const;
  // True for (and consumes) a worker's answer to a chunk this rank took over in an earlier run.
  bool drop_stale(std::size_t worker, const Envelope& e);

  Link& link_;
  std::vector<FarmWorker> workers_;
  std::vector<std::size_t> stale_;  // per worker: answers still due for chunks taken over
  std::size_t taken_over_ = 0, confirmed_ = 0;
};

// A worker's side: what it does with commands and chunks.
class FarmHandler {
 public:
  virtual ~FarmHandler() = default;
  // The reply, if the command wants one (an empty packet is sent for nullopt).
  virtual std::optional<Packet> command(Packet& body) = 0;
  virtual void compute(std::uint64_t job, std::size_t first, std::size_t last, std::span<double> out) = 0;
  // Sent to rank 0 with the message of an exception thrown by command() or compute().
  virtual std::uint64_t failure_kind(const std::exception&) const { return 0; }
};

// Serves rank 0 until kShutdown. Waits for rank 0 without a time limit (it may run serial
// work between batches); if rank 0 dies, the launcher ends this process. while_waiting is
// called between polls.
void serve(Link& link, FarmHandler& handler, const WaitCallback& while_waiting = {});

}  // namespace ladrc::distributed
