#include "optimizer/summary.hpp"

#include <cstdio>

namespace ladrc::optimizer {

std::string Summary::brief_report() const {
  char line[256];
  std::string out = optimizer + ": " + to_string(stop_reason);
  if (!message.empty()) out += " (" + message + ")";
  out += "\n";
  std::snprintf(line, sizeof line, "best cost %.10g after %zu evaluations in %zu iterations (%.3g s)\n", best_cost,
                evaluations, iterations, wall_seconds);
  out += line;
  if (local_searches > 0) {
    std::snprintf(line, sizeof line, "steepest descent: %zu runs, %zu improved, %zu evaluations\n", local_searches,
                  local_improvements, local_evaluations);
    out += line;
  }
  return out;
}

}  // namespace ladrc::optimizer
