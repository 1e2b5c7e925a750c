#pragma once
// The one exception type that means "the user's input is wrong": it maps to exit code 2.
// The message names the file and the field (a JSON pointer) and the rule that was broken.

#include <stdexcept>
#include <string>

namespace ladrc::config {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Exit codes fixed by DESIGN.md section 4.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130;

}  // namespace ladrc::config
