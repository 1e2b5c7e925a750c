#include "objectives/cost.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ladrc::objectives {

const char* criterion_name(Criterion c) {
  switch (c) {
    case Criterion::kItae:
      return "itae";
    case Criterion::kIae:
      return "iae";
    case Criterion::kIse:
      return "ise";
    case Criterion::kItse:
      return "itse";
  }
  return "itae";
}

bool criterion_from_name(const std::string& name, Criterion& out) {
  for (Criterion c : {Criterion::kItae, Criterion::kIae, Criterion::kIse, Criterion::kItse}) {
    if (name == criterion_name(c)) {
      out = c;
      return true;
    }
  }
  return false;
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
    double criterion = 0.0;
    switch (spec.criterion) {
      case Criterion::kItae:
        criterion = ch.itae;
        break;
      case Criterion::kIae:
        criterion = ch.iae;
        break;
      case Criterion::kIse:
        criterion = ch.ise;
        break;
      case Criterion::kItse:
        criterion = ch.itse;
        break;
    }
    cost += spec.weights[c] * criterion;
    cost += spec.overshoot_weight * ch.overshoot_percent;
    if (spec.settling_weight > 0.0) {
      cost += spec.settling_weight * (std::isnan(ch.settling_time) ? m.flown_time : ch.settling_time);
    }
  }
  cost += spec.effort_weight * m.effort + spec.saturation_weight * m.saturation_fraction;
  // A finite flight can still produce an overflowing integral; keep the order total.
  return std::isfinite(cost) ? cost : spec.divergence_penalty;
}

}  // namespace ladrc::objectives
