#include "output/metrics_json.hpp"

#include <cmath>

namespace ladrc::output {
namespace {

config::Json number_or_null(double v) { return std::isfinite(v) ? config::Json(v) : config::Json(nullptr); }

// nlohmann writes a non-finite number as null, which here means "not applicable".
config::Json number(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0.0 ? "inf" : "-inf";
}

}  // namespace

config::Json metrics_to_json(const simulation::RolloutMetrics& m, const simulation::Scenario& s, double cost) {
  config::Json channels = config::Json::object();
  for (int c = 0; c < simulation::kChannelCount; ++c) {
    const simulation::ChannelMetrics& ch = m.channels[c];
    if (!ch.tracked) continue;
    channels[simulation::kChannelNames[c]] = {
        {"iae", number(ch.iae)},
        {"ise", number(ch.ise)},
        {"itae", number(ch.itae)},
        {"itse", number(ch.itse)},
        {"max_abs_error", number(ch.max_abs_error)},
        {"rms_error", number(ch.rms_error)},
        {"steps", ch.step_count},
        {"overshoot_percent", ch.step_count ? number(ch.overshoot_percent) : config::Json(nullptr)},
        {"rise_time", ch.step_count ? number_or_null(ch.rise_time) : config::Json(nullptr)},
        {"settling_time", ch.step_count ? number_or_null(ch.settling_time) : config::Json(nullptr)},
        {"settled", ch.settled},
    };
  }
  config::Json rates_by_axis = config::Json::object();
  for (int k = 0; k < 4; ++k)
    rates_by_axis[simulation::kCommandAxisNames[k].name] = number(m.rotor_rate_rms_by_axis[k]);
  return {
      {"scenario", s.name},
      {"cost", number(cost)},
      {"diverged", m.diverged},
      {"divergence_reason", simulation::divergence_reason_name(m.reason)},
      {"divergence_time", number_or_null(m.divergence_time)},
      {"flown_time", number(m.flown_time)},
      {"duration", number(m.duration)},
      {"steps", m.steps},
      {"effort", number(m.effort)},
      {"saturation_fraction", number(m.saturation_fraction)},
      {"rotor_rate_rms", number(m.rotor_rate_rms)},
      {"max_rotor_step", number(m.max_rotor_step)},
      {"rotor_rate_rms_by_axis", rates_by_axis},
      {"max_abs_phi", number(m.max_abs_phi)},
      {"max_abs_theta", number(m.max_abs_theta)},
      {"tilt_excess", number(m.tilt_excess)},
      {"tilt_limit", number(m.tilt_limit)},
      {"hover_rotor_speed", number(m.hover_rotor_speed)},
      {"channels", channels},
  };
}

}  // namespace ladrc::output
