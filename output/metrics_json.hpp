#pragma once
// RolloutMetrics as JSON (simulate --metrics, tune's metrics.json). Undefined figures
// (a rise that never happened, a step that never settled) are null, never NaN.

#include "config/json_reader.hpp"
#include "simulation/rollout_metrics.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::output {

config::Json metrics_to_json(const simulation::RolloutMetrics& metrics, const simulation::Scenario& scenario,
                             double cost);

}  // namespace ladrc::output
