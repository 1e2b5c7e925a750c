#pragma once
// RolloutMetrics as JSON (simulate --metrics, tune's metrics.json). Undefined figures
// (a rise that never happened, a step that never settled) are null, never NaN.

#include "app/json_reader.hpp"
#include "objectives/rollout_metrics.hpp"
#include "objectives/scenario.hpp"

namespace ladrc::app {

Json metrics_to_json(const objectives::RolloutMetrics& metrics, const objectives::Scenario& scenario, double cost);

}  // namespace ladrc::app
