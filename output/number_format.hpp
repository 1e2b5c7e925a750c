#pragma once
// Numbers in outputs are written in their shortest round-trip form (DESIGN.md section 4):
// reading one back gives the same double, so a trace can be replayed exactly.

#include <charconv>
#include <string>

namespace ladrc::output {

inline void append_number(std::string& out, double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

}  // namespace ladrc::output
