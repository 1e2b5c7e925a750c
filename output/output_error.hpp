#pragma once
// The exception that means "the tool could not write what it computed": a full disk, a
// read-only file system, a FIFO nobody reads. It maps to exit code 1, not 2 (the input was
// fine), and its message names the file as the user gave it (docs/hardening.md).

#include <stdexcept>
#include <string>

namespace ladrc::output {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ladrc::output
