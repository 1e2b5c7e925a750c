#include "objectives/cost.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

namespace ladrc::objectives {

namespace {

// The integral each criterion scores, indexed by Criterion (kCriterionNames's order).
constexpr double simulation::ChannelMetrics::*kCriterionIntegral[] = {
    &simulation::ChannelMetrics::itae, &simulation::ChannelMetrics::iae, &simulation::ChannelMetrics::ise,
    &simulation::ChannelMetrics::itse};
static_assert(std::size(kCriterionIntegral) == kCriterionNames.size(), "one integral per criterion");

}  // namespace

double scored_rotor_rate(const CostSpec& spec, const simulation::RolloutMetrics& m) {
  const auto& axes = spec.smoothness_axes;
  // All four: the whole RMS as measured, so that a job without the key scores as it did.
  if (std::all_of(axes.begin(), axes.end(), [](bool counted) { return counted; })) return m.rotor_rate_rms;
  double squares = 0.0;
  for (int k = 0; k < 4; ++k)
    if (axes[k]) squares += m.rotor_rate_rms_by_axis[k] * m.rotor_rate_rms_by_axis[k];
  return std::sqrt(squares);
}

std::vector<std::string> CostSpec::validate() const {
  std::vector<std::string> errors;
  auto check = [&](const std::string& field, double v) {
    if (!std::isfinite(v) || v < 0.0) {
      std::ostringstream m;
      m << field << ": must be a finite weight >= 0, got " << v;
      errors.push_back(m.str());
    }
  };
  for (int c = 0; c < simulation::kChannelCount; ++c)
    check(std::string("weights/") + simulation::kChannelNames[c], weights[c]);
  check("overshoot_weight", overshoot_weight);
  check("settling_weight", settling_weight);
  check("effort_weight", effort_weight);
  check("saturation_weight", saturation_weight);
  check("smoothness_weight", smoothness_weight);
  check("tilt_weight", tilt_weight);
  if (std::none_of(smoothness_axes.begin(), smoothness_axes.end(), [](bool counted) { return counted; }))
    errors.push_back("smoothness_axes: must name at least one command axis");
  if (!std::isfinite(divergence_penalty) || divergence_penalty <= 0.0 || divergence_penalty > 1e200) {
    std::ostringstream m;
    m << "divergence_penalty: must be a positive finite number <= 1e200, got " << divergence_penalty;
    errors.push_back(m.str());
  }
  return errors;
}

double rollout_cost(const CostSpec& spec, const simulation::RolloutMetrics& m) {
  if (m.diverged) {
    const double fraction = m.duration > 0.0 ? std::clamp(m.divergence_time / m.duration, 0.0, 1.0) : 0.0;
    return spec.divergence_penalty * (2.0 - fraction);
  }
  double cost = 0.0;
  for (int c = 0; c < simulation::kChannelCount; ++c) {
    const simulation::ChannelMetrics& ch = m.channels[c];
    if (!ch.tracked || spec.weights[c] == 0.0) continue;
    const double criterion = ch.*kCriterionIntegral[static_cast<int>(spec.criterion)];
    cost += spec.weights[c] * criterion;
    cost += spec.overshoot_weight * ch.overshoot_percent;
    if (spec.settling_weight > 0.0) {
      cost += spec.settling_weight * (std::isnan(ch.settling_time) ? m.flown_time : ch.settling_time);
    }
  }
  cost += spec.effort_weight * m.effort + spec.saturation_weight * m.saturation_fraction;
  // Added only when weighted, so that a job without them scores exactly as before.
  if (spec.smoothness_weight > 0.0) cost += spec.smoothness_weight * (scored_rotor_rate(spec, m) / m.hover_rotor_speed);
  if (spec.tilt_weight > 0.0) cost += spec.tilt_weight * m.tilt_excess;
  // A finite flight can still produce an overflowing integral; keep the order total.
  return std::isfinite(cost) ? cost : spec.divergence_penalty;
}

}  // namespace ladrc::objectives
