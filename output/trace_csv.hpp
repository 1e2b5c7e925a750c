#pragma once
// The trace CSV of DESIGN.md section 4: `#` lines with the true plant's parameters
// (name = value), a header row, then one row per control period.

#include <string>

#include "simulation/trace_recorder.hpp"

namespace ladrc::output {

std::string format_trace_csv(const simulation::TraceRecorder& trace);

}  // namespace ladrc::output
