#pragma once
// The trace CSV of DESIGN.md section 4: a header row, then one row per control period.

#include <string>

#include "objectives/trace_recorder.hpp"

namespace ladrc::app {

std::string format_trace_csv(const objectives::TraceRecorder& trace);

}  // namespace ladrc::app
