#pragma once
// The trace CSV of DESIGN.md section 4: `#` lines with the true plant's parameters
// (name = value), a header row, then one row per control period.

#include <string>
#include <utility>
#include <vector>

#include "simulation/trace_recorder.hpp"

namespace ladrc::output {

// `values` row-major, one row per period, columns.size() values a row; `plant_parameters` the
// `#` lines (TraceRecorder::plant_parameters()), so that every trace the tool writes, from
// `simulate --trace` or `report --traces`, can be replayed from itself.
std::string format_trace_csv(const std::vector<std::pair<std::string, double>>& plant_parameters,
                             const std::vector<std::string>& columns, const std::vector<double>& values);
inline std::string format_trace_csv(const simulation::TraceRecorder& trace) {
  return format_trace_csv(trace.plant_parameters(), trace.columns(), trace.values());
}

}  // namespace ladrc::output
