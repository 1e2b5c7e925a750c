#include "distributed/link.hpp"

#include <sched.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <thread>

#include "distributed/mpi_runtime.hpp"

namespace ladrc::distributed {
namespace {

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

}  // namespace

void Backoff::pause() {
  constexpr auto kSpin = std::chrono::milliseconds(1);
  const auto now = Clock::now();
  if (!started_) {
    started_ = true;
    since_ = now;
    sleeps_ = 0;
  }
  if (now - since_ < kSpin) {
    sched_yield();
    return;
  }
  const auto sleep = std::min(std::chrono::microseconds(50 << std::min(sleeps_, 5)), std::chrono::microseconds(1000));
  ++sleeps_;
  std::this_thread::sleep_for(sleep);
}

Link::Link(double timeout_seconds) : timeout_(timeout_seconds) {
  if (!(timeout_seconds > 0.0) || !std::isfinite(timeout_seconds))
    throw std::invalid_argument("link timeout must be a finite number of seconds > 0");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Link::~Link() {
  // Sends still pending belong to a job that is ending (a peer is lost): the requests are
  // freed and their buffers kept until the process exits, since MPI may still read them.
  static std::vector<std::vector<std::byte>> kept_until_exit;
  for (PendingSend& p : pending_) {
    MPI_Request_free(&p.request);
    kept_until_exit.push_back(std::move(p.bytes));
  }
}

void Link::post(int to, int tag, Packet body) {
  PendingSend p{to, MPI_REQUEST_NULL, body.bytes(), Clock::now()};
  if (p.bytes.size() > static_cast<std::size_t>(INT_MAX)) throw std::length_error("message larger than 2 GiB");
  const int rc =
      MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &p.request);
  if (rc != MPI_SUCCESS) throw RankLost(to, "sending to rank " + std::to_string(to) + " failed: " + mpi_error_text(rc));
  pending_.push_back(std::move(p));
}

void Link::progress() {
  const auto now = Clock::now();
  for (auto it = pending_.begin(); it != pending_.end();) {
    int done = 0;
    const int rc = MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
    if (rc != MPI_SUCCESS)
      throw RankLost(it->to, "sending to rank " + std::to_string(it->to) + " failed: " + mpi_error_text(rc));
    if (done) {
      it = pending_.erase(it);
      continue;
    }
    if (std::chrono::duration<double>(now - it->posted).count() > timeout_)
      throw RankLost(it->to, "rank " + std::to_string(it->to) + " did not take a message within " +
                                 seconds_text(timeout_) + " (the process died, hangs, or its host is unreachable)");
    ++it;
  }
}

void Link::flush(const std::function<void()>& while_waiting) {
  Backoff backoff;
  for (progress(); !pending_.empty(); progress()) {
    if (while_waiting) while_waiting();
    backoff.pause();
  }
}

std::optional<Envelope> Link::try_receive(int source) {
  int flag = 0;
  MPI_Message message;
  MPI_Status status;
  int rc = MPI_Improbe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &message, &status);
  if (rc != MPI_SUCCESS) throw RankLost(source, "receiving failed: " + mpi_error_text(rc));
  if (!flag) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::vector<std::byte> bytes(static_cast<std::size_t>(count));
  rc = MPI_Mrecv(bytes.data(), count, MPI_BYTE, &message, MPI_STATUS_IGNORE);
  if (rc != MPI_SUCCESS)
    throw RankLost(status.MPI_SOURCE,
                   "receiving from rank " + std::to_string(status.MPI_SOURCE) + " failed: " + mpi_error_text(rc));
  return Envelope{status.MPI_SOURCE, status.MPI_TAG, Packet(std::move(bytes))};
}

Envelope Link::receive(int source, double timeout_seconds, const std::function<void()>& while_waiting) {
  const auto start = Clock::now();
  Backoff backoff;
  for (;;) {
    progress();
    if (auto e = try_receive(source)) return std::move(*e);
    if (while_waiting) while_waiting();
    if (timeout_seconds > 0.0 && std::chrono::duration<double>(Clock::now() - start).count() > timeout_seconds) {
      throw RankLost(source, (source == kAnySource ? std::string("a rank") : "rank " + std::to_string(source)) +
                                 " did not answer within " + seconds_text(timeout_seconds) +
                                 " (the process died, hangs, or its host is unreachable)");
    }
    backoff.pause();
  }
}

}  // namespace ladrc::distributed
