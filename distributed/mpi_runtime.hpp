#pragma once
// MPI for the life of one command: MPI_Init_thread on construction, MPI_Finalize on
// destruction, or abort() to end every rank at once when the job cannot finish cleanly
// (a rank is lost, so a collective finalize could wait forever).
//
// Only the thread that constructed it calls MPI (MPI_THREAD_FUNNELED); the OpenMP threads
// of a rank fly rollouts and never touch MPI. Errors on MPI_COMM_WORLD are returned
// (MPI_ERRORS_RETURN), not fatal, so that a lost peer is reported by this program with a
// message and a checkpoint instead of by the MPI library's default abort.

#include <string>

namespace ladrc::distributed {

class MpiRuntime {
 public:
  MpiRuntime();
  ~MpiRuntime();
  MpiRuntime(const MpiRuntime&) = delete;
  MpiRuntime& operator=(const MpiRuntime&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  const std::string& host() const { return host_; }
  // MPI_Abort(MPI_COMM_WORLD, code): the launcher ends every rank; does not return.
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0;
  int size_ = 1;
  std::string host_;
};

// Text of an MPI error code, for messages.
std::string mpi_error_text(int code);

}  // namespace ladrc::distributed
