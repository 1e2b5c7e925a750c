#pragma once
// RolloutMetrics as JSON (simulate --metrics, tune's metrics.json). Undefined figures
// (a rise that never happened, a step that never settled) are null, never NaN. A figure
// that is defined but overflowed (an integral of a flight that blew up before the guard
// stopped it) is the string "inf" or "-inf" ("nan" if it is not a number at all): JSON has
// no infinity, and null would say "not applicable" (docs/hardening.md).

#include "config/json_reader.hpp"
#include "simulation/rollout_metrics.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::output {

config::Json metrics_to_json(const simulation::RolloutMetrics& metrics, const simulation::Scenario& scenario,
                             double cost);

}  // namespace ladrc::output
