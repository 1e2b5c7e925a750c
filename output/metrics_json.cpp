#include "output/metrics_json.hpp"

#include <cmath>

namespace ladrc::output {
namespace {

config::Json number_or_null(double v) { return std::isfinite(v) ? config::Json(v) : config::Json(nullptr); }

}  // namespace

config::Json metrics_to_json(const simulation::RolloutMetrics& m, const simulation::Scenario& s, double cost) {
  config::Json channels = config::Json::object();
  for (int c = 0; c < simulation::kChannelCount; ++c) {
    const simulation::ChannelMetrics& ch = m.channels[c];
    if (!ch.tracked) continue;
    channels[simulation::kChannelNames[c]] = {
        {"iae", ch.iae},
        {"ise", ch.ise},
        {"itae", ch.itae},
        {"itse", ch.itse},
        {"max_abs_error", ch.max_abs_error},
        {"rms_error", ch.rms_error},
        {"steps", ch.step_count},
        {"overshoot_percent", ch.step_count ? config::Json(ch.overshoot_percent) : config::Json(nullptr)},
        {"rise_time", ch.step_count ? number_or_null(ch.rise_time) : config::Json(nullptr)},
        {"settling_time", ch.step_count ? number_or_null(ch.settling_time) : config::Json(nullptr)},
        {"settled", ch.settled},
    };
  }
  config::Json rates_by_axis = config::Json::object();
  for (int k = 0; k < 4; ++k) rates_by_axis[simulation::kCommandAxisNames[k].name] = m.rotor_rate_rms_by_axis[k];
  return {
      {"scenario", s.name},
      {"cost", cost},
      {"diverged", m.diverged},
      {"divergence_reason", simulation::divergence_reason_name(m.reason)},
      {"divergence_time", number_or_null(m.divergence_time)},
      {"flown_time", m.flown_time},
      {"duration", m.duration},
      {"steps", m.steps},
      {"effort", m.effort},
      {"saturation_fraction", m.saturation_fraction},
      {"rotor_rate_rms", m.rotor_rate_rms},
      {"max_rotor_step", m.max_rotor_step},
      {"rotor_rate_rms_by_axis", rates_by_axis},
      {"max_abs_phi", m.max_abs_phi},
      {"max_abs_theta", m.max_abs_theta},
      {"tilt_excess", m.tilt_excess},
      {"tilt_limit", m.tilt_limit},
      {"hover_rotor_speed", m.hover_rotor_speed},
      {"channels", channels},
  };
}

}  // namespace ladrc::output
