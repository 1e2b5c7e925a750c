#include "distributed/work_farm.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <deque>
#include <limits>

namespace ladrc::distributed {
namespace {

// kFailure's job field for a failed command (no job).
constexpr std::uint64_t kNoJob = std::numeric_limits<std::uint64_t>::max();

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

std::string range_text(std::size_t first, std::size_t last) {
  return "[" + std::to_string(first) + ", " + std::to_string(last) + ")";
}

RemoteFailure read_failure(int rank, Packet& body, std::uint64_t* job, std::size_t* first) {
  *job = body.u64();
  *first = body.u64();
  const std::uint64_t kind = body.u64();
  return RemoteFailure(rank, kind, body.string());
}

}  // namespace

Farm::Farm(Link& link, std::vector<FarmWorker> workers)
    : link_(link), workers_(std::move(workers)), stale_(workers_.size(), 0) {
  for (const FarmWorker& w : workers_) {
    if (w.rank <= 0 || w.rank >= link_.size())
      throw std::invalid_argument("farm worker rank " + std::to_string(w.rank) + " is not a worker");
  }
}

void Farm::set_threads(std::size_t worker, std::size_t threads) {
  workers_.at(worker).threads = std::max<std::size_t>(threads, 1);
}

std::size_t Farm::worker_index(int rank) const {
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    if (workers_[i].rank == rank) return i;
  }
  throw std::runtime_error("message from rank " + std::to_string(rank) + ", which is not a worker of this farm");
}

std::vector<Packet> Farm::command_all(const Packet& body, bool want_replies, const WaitCallback& while_waiting) {
  Packet message;
  message.put_u64(want_replies ? 1 : 0).put_packet(body);
  for (const FarmWorker& w : workers_) link_.post(w.rank, kCommand, message);
  std::vector<Packet> replies;
  if (!want_replies) return replies;
  std::vector<std::optional<Packet>> by_worker(workers_.size());
  const auto start = Clock::now();
  Backoff backoff;
  for (std::size_t received = 0; received < workers_.size();) {
    link_.progress();
    if (auto e = link_.try_receive()) {
      const std::size_t w = worker_index(e->source);
      if (drop_stale(w, *e)) continue;
      if (e->tag == kFailure) {
        std::uint64_t job = 0;
        std::size_t first = 0;
        throw read_failure(e->source, e->body, &job, &first);
      }
      if (e->tag != kReply || by_worker[w])
        throw std::runtime_error("unexpected message (tag " + std::to_string(e->tag) + ") from rank " +
                                 std::to_string(e->source));
      by_worker[w] = std::move(e->body);
      ++received;
      backoff.reset();
      continue;
    }
    if (while_waiting) while_waiting();
    if (std::chrono::duration<double>(Clock::now() - start).count() > link_.timeout_seconds()) {
      std::size_t w = 0;
      while (by_worker[w]) ++w;
      throw RankLost(workers_[w].rank, "rank " + std::to_string(workers_[w].rank) + " did not answer within " +
                                           seconds_text(link_.timeout_seconds()) +
                                           " (the process died, hangs, or its host is unreachable)");
    }
    backoff.pause();
  }
  for (auto& r : by_worker) replies.push_back(std::move(*r));
  return replies;
}

void Farm::run(std::uint64_t job, const Packet* setup, std::span<double> results, std::size_t local_threads,
               const ChunkFunction& compute_local, const WaitCallback& while_waiting) {
  struct Range {
    std::size_t first, last;
    bool stolen = false;  // computed here meanwhile: the worker's answer is only a check
  };
  const std::size_t count = results.size();
  local_threads = std::max<std::size_t>(local_threads, 1);
  std::size_t all_threads = local_threads;
  for (const FarmWorker& w : workers_) all_threads += w.threads;
  std::vector<std::deque<Range>> held(workers_.size());
  std::vector<bool> set_up(workers_.size(), setup == nullptr);
  Packet setup_message;
  if (setup) setup_message.put_u64(0).put_packet(*setup);
  std::vector<Clock::time_point> heard(workers_.size(), Clock::now());
  std::size_t next = 0, done = 0;
  std::size_t failed_first = std::numeric_limits<std::size_t>::max();
  std::exception_ptr failure;
  std::vector<std::size_t> local_failures;  // first items of chunks that failed here
  auto failed_here = [&](std::size_t first) {
    return std::find(local_failures.begin(), local_failures.end(), first) != local_failures.end();
  };
  auto record_failure = [&](std::size_t first, std::exception_ptr e) {
    if (first < failed_first) {
      failed_first = first;
      failure = std::move(e);
    }
  };
  // The next guided chunk for a rank with `threads` threads (header comment).
  auto next_chunk = [&](std::size_t threads) {
    const std::size_t remaining = count - next;
    const std::size_t guided = (remaining * threads + 2 * all_threads - 1) / (2 * all_threads);
    const Range r{next, next + std::min(remaining, std::max(threads, guided)), false};
    next = r.last;
    return r;
  };
  // A worker gets a chunk when it holds none, and a second one to keep queued only while
  // more than one item per thread in all is left: in a small batch a queued chunk would be
  // work rank 0 could have done at once.
  auto hand_out = [&](std::size_t w) {
    if (next >= count || held[w].size() >= 2) return;
    if (!held[w].empty() && count - next <= all_threads) return;
    const Range r = next_chunk(workers_[w].threads);
    if (!set_up[w]) {
      link_.post(workers_[w].rank, kCommand, setup_message);
      set_up[w] = true;
    }
    if (held[w].empty()) heard[w] = Clock::now();
    held[w].push_back(r);
    link_.post(workers_[w].rank, kChunk, Packet().put_u64(job).put_u64(r.first).put_u64(r.last));
  };
  auto take = [&](Envelope& e) {
    const std::size_t w = worker_index(e.source);
    if (drop_stale(w, e)) return;
    std::uint64_t their_job = 0;
    std::size_t first = 0, last = 0;
    const bool known = !held[w].empty();
    const Range front = known ? held[w].front() : Range{0, 0, false};
    if (e.tag == kResult) {
      their_job = e.body.u64();
      first = e.body.u64();
      last = e.body.u64();
      const std::vector<double> values = e.body.f64s();
      if (their_job != job || values.size() != last - first || !known || front.first != first || front.last != last) {
        throw std::runtime_error("rank " + std::to_string(e.source) + " returned items " + range_text(first, last) +
                                 " of job " + std::to_string(their_job) + ", which it was not computing");
      }
      const auto at = results.begin() + static_cast<std::ptrdiff_t>(first);
      if (!front.stolen) {
        std::copy(values.begin(), values.end(), at);
      } else if (!failed_here(first) && !std::equal(values.begin(), values.end(), at, [](double a, double b) {
                   return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
                 })) {
        throw std::runtime_error("rank " + std::to_string(e.source) + " computed items " + range_text(first, last) +
                                 " differently from rank 0: every rank must run the same build on the same input");
      } else {
        ++confirmed_;
      }
    } else if (e.tag == kFailure) {
      RemoteFailure f = read_failure(e.source, e.body, &their_job, &first);
      if (their_job != job || !known || front.first != first) throw f;  // a failed command
      last = front.last;
      if (!front.stolen) record_failure(first, std::make_exception_ptr(f));
    } else {
      throw std::runtime_error("unexpected message (tag " + std::to_string(e.tag) + ") from rank " +
                               std::to_string(e.source));
    }
    if (!front.stolen) done += last - first;
    held[w].pop_front();
    heard[w] = Clock::now();
    hand_out(w);
    hand_out(w);
  };
  // With nothing left to hand out, this rank takes over the chunk a worker holds queued
  // behind the one it computes (the largest such): a worker that is slow, or descheduled on
  // a shared machine, then delays the batch by one chunk at most.
  auto steal = [&]() -> bool {
    std::size_t victim = workers_.size(), size = 0;
    for (std::size_t w = 0; w < workers_.size(); ++w) {
      if (held[w].size() < 2 || held[w].back().stolen) continue;
      const std::size_t n = held[w].back().last - held[w].back().first;
      if (n > size) {
        victim = w;
        size = n;
      }
    }
    if (victim == workers_.size()) return false;
    Range& r = held[victim].back();
    r.stolen = true;
    ++taken_over_;
    try {
      compute_local(r.first, r.last, results.subspan(r.first, r.last - r.first));
    } catch (...) {
      record_failure(r.first, std::current_exception());
      local_failures.push_back(r.first);
    }
    done += r.last - r.first;
    return true;
  };

  for (int round = 0; round < 2; ++round) {
    for (std::size_t w = 0; w < workers_.size(); ++w) hand_out(w);
  }
  Backoff backoff;
  while (done < count) {
    link_.progress();
    bool took = false;
    while (auto e = link_.try_receive()) {
      take(*e);
      took = true;
    }
    if (while_waiting) while_waiting();
    // Only after draining every waiting message: a result that arrived while this rank
    // computed is not a late one.
    const auto now = Clock::now();
    for (std::size_t w = 0; w < workers_.size(); ++w) {
      if (held[w].empty()) continue;
      const double silent = std::chrono::duration<double>(now - heard[w]).count();
      if (silent > link_.timeout_seconds()) {
        throw RankLost(workers_[w].rank, "rank " + std::to_string(workers_[w].rank) + " did not return items " +
                                             range_text(held[w].front().first, held[w].front().last) + " within " +
                                             seconds_text(link_.timeout_seconds()) +
                                             " (the process died, hangs, or its host is unreachable)");
      }
    }
    if (next < count) {
      const Range r = next_chunk(local_threads);
      try {
        compute_local(r.first, r.last, results.subspan(r.first, r.last - r.first));
      } catch (...) {
        record_failure(r.first, std::current_exception());
      }
      done += r.last - r.first;
      backoff.reset();
      continue;
    }
    if (steal()) {
      backoff.reset();
      continue;
    }
    if (took) {
      backoff.reset();
    } else {
      backoff.pause();
    }
  }
  // Chunks still held are stolen ones: their answers arrive later and are dropped then.
  for (std::size_t w = 0; w < workers_.size(); ++w) stale_[w] += held[w].size();
  if (failure) std::rethrow_exception(failure);
}

bool Farm::drop_stale(std::size_t worker, const Envelope& e) {
  if ((e.tag != kResult && e.tag != kFailure) || stale_[worker] == 0) return false;
  Packet body = e.body;
  if (body.u64() == kNoJob) return false;  // a failed command is never stale
  // Answers of one worker arrive in the order it was sent the chunks, so the stale ones
  // (of an earlier job) come before any of the current job.
  --stale_[worker];
  return true;
}

void Farm::shutdown() {
  for (const FarmWorker& w : workers_) link_.post(w.rank, kShutdown, Packet());
  link_.flush();
}

void serve(Link& link, FarmHandler& handler, const WaitCallback& while_waiting) {
  for (;;) {
    Envelope e = link.receive(0, 0.0, while_waiting);
    if (e.tag == kShutdown) {
      link.flush();
      return;
    }
    if (e.tag == kCommand) {
      const bool wants_reply = e.body.u64() != 0;
      try {
        std::optional<Packet> reply = handler.command(e.body);
        if (wants_reply) link.post(0, kReply, reply ? std::move(*reply) : Packet());
      } catch (const std::exception& x) {
        link.post(0, kFailure,
                  Packet().put_u64(kNoJob).put_u64(0).put_u64(handler.failure_kind(x)).put_string(x.what()));
      }
    } else if (e.tag == kChunk) {
      const std::uint64_t job = e.body.u64();
      const std::size_t first = e.body.u64();
      const std::size_t last = e.body.u64();
      try {
        if (last < first) throw std::runtime_error("chunk " + range_text(first, last) + " is empty or reversed");
        std::vector<double> out(last - first);
        handler.compute(job, first, last, out);
        link.post(0, kResult, Packet().put_u64(job).put_u64(first).put_u64(last).put_f64s(out));
      } catch (const std::exception& x) {
        link.post(0, kFailure,
                  Packet().put_u64(job).put_u64(first).put_u64(handler.failure_kind(x)).put_string(x.what()));
      }
    } else {
      throw std::runtime_error("unexpected message (tag " + std::to_string(e.tag) + ") from rank 0");
    }
    link.progress();
  }
}

}  // namespace ladrc::distributed
