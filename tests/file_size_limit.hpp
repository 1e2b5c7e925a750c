#pragma once
// A full disk without mounting one: under a file-size limit (RLIMIT_FSIZE) a write past it
// fails with EFBIG as a full disk's fails with ENOSPC, once SIGXFSZ is ignored.

#include <signal.h>
#include <sys/resource.h>

#include <stdexcept>
#include <string>

#include "output/output_error.hpp"

namespace ladrc::testing {

// Runs `write` with files limited to `bytes`; returns the message of the OutputError it threw
// ("" when it threw none). The limit and the signal's handling are restored either way.
template <typename Write>
std::string output_error_under_file_size_limit(rlim_t bytes, Write write) {
  struct rlimit saved {};
  if (::getrlimit(RLIMIT_FSIZE, &saved) != 0) throw std::runtime_error("getrlimit failed");
  const auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = bytes;
  std::string message;
  if (::setrlimit(RLIMIT_FSIZE, &small) == 0) {
    try {
      write();
    } catch (const output::OutputError& e) {
      message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &saved);
  }
  ::signal(SIGXFSZ, old_handler);
  return message;
}

}  // namespace ladrc::testing
