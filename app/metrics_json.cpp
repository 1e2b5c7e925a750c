#include "app/metrics_json.hpp"

#include <cmath>

namespace ladrc::app {
namespace {

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

Json metrics_to_json(const objectives::RolloutMetrics& m, const objectives::Scenario& s, double cost) {
  Json channels = Json::object();
  for (int c = 0; c < objectives::kChannelCount; ++c) {
    const objectives::ChannelMetrics& ch = m.channels[c];
    if (!ch.tracked) continue;
    channels[objectives::kChannelNames[c]] = {
        {"iae", ch.iae},
        {"ise", ch.ise},
        {"itae", ch.itae},
        {"itse", ch.itse},
        {"max_abs_error", ch.max_abs_error},
        {"rms_error", ch.rms_error},
        {"steps", ch.step_count},
        {"overshoot_percent", ch.step_count ? Json(ch.overshoot_percent) : Json(nullptr)},
        {"rise_time", ch.step_count ? number_or_null(ch.rise_time) : Json(nullptr)},
        {"settling_time", ch.step_count ? number_or_null(ch.settling_time) : Json(nullptr)},
        {"settled", ch.settled},
    };
  }
  return {
      {"scenario", s.name},
      {"cost", cost},
      {"diverged", m.diverged},
      {"divergence_reason", objectives::divergence_reason_name(m.reason)},
      {"divergence_time", number_or_null(m.divergence_time)},
      {"flown_time", m.flown_time},
      {"duration", m.duration},
      {"steps", m.steps},
      {"effort", m.effort},
      {"saturation_fraction", m.saturation_fraction},
      {"channels", channels},
  };
}

}  // namespace ladrc::app
