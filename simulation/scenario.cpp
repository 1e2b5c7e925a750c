#include "simulation/scenario.hpp"

#include <cmath>
#include <sstream>

namespace ladrc::simulation {

bool Scenario::tracked(Channel c) const {
  switch (c) {
    case Channel::kX:
    case Channel::kY:
      return !attitude_mode;
    case Channel::kPhi:
    case Channel::kTheta:
      return attitude_mode;
    case Channel::kZ:
    case Channel::kPsi:
      return true;
  }
  return false;
}

std::vector<std::string> Scenario::validate() const {
  std::vector<std::string> errors;
  auto fail = [&](const std::string& field, double v, const char* rule) {
    std::ostringstream m;
    m << field << ": " << rule << ", got " << v;
    errors.push_back(m.str());
  };
  if (!std::isfinite(duration) || duration <= 0.0 || duration > 3600.0)
    fail("duration", duration, "must be a time in (0, 3600] s");
  for (int i = 0; i < plant::kStateSize; ++i) {
    if (!std::isfinite(initial_state[i]))
      fail(std::string("initial_state/") + plant::kStateNames[i], initial_state[i], "must be finite");
  }
  for (int c = 0; c < kChannelCount; ++c) {
    auto more = references[c].validate(std::string("references/") + kChannelNames[c]);
    errors.insert(errors.end(), more.begin(), more.end());
  }
  if (!std::isfinite(noise.level) || noise.level < 0.0 || noise.level > 1.0)
    fail("noise/level", noise.level, "must be in [0, 1] (0.05 is 5 %)");
  for (int i = 0; i < plant::kStateSize; ++i) {
    if (!std::isfinite(noise.scale[i]) || noise.scale[i] < 0.0)
      fail(std::string("noise/scale/") + plant::kStateNames[i], noise.scale[i], "must be a finite scale >= 0");
  }
  auto append = [&](std::vector<std::string> more, const char* prefix) {
    for (auto& e : more) errors.push_back(prefix + e);
  };
  append(disturbances.validate(), "");
  append(faults.validate(), "");
  append(variation.validate(), "plant_variation/");
  if (!(guard.max_tilt > 0.0)) fail("divergence/max_tilt", guard.max_tilt, "must be a positive angle");
  if (!std::isfinite(guard.ground_z)) fail("divergence/ground_z", guard.ground_z, "must be finite");
  if (!(guard.max_position_error > 0.0))
    fail("divergence/max_position_error", guard.max_position_error, "must be positive");
  if (!(guard.max_speed > 0.0)) fail("divergence/max_speed", guard.max_speed, "must be positive");
  if (!(guard.max_rate > 0.0)) fail("divergence/max_rate", guard.max_rate, "must be positive");
  if (!(metrics.settling_band > 0.0 && metrics.settling_band < 1.0))
    fail("metrics/settling_band", metrics.settling_band, "must be in (0, 1)");
  if (!(metrics.rise_low >= 0.0 && metrics.rise_low < metrics.rise_high && metrics.rise_high <= 1.0))
    fail("metrics/rise_low", metrics.rise_low, "must satisfy 0 <= rise_low < rise_high <= 1");
  if (!std::isfinite(fault_processor.filter_tau) || fault_processor.filter_tau < 0.0 ||
      fault_processor.filter_tau > 10.0)
    fail("fault_processor/filter_tau", fault_processor.filter_tau, "must be a time in [0, 10] s (0: unfiltered)");
  if (initial_state[plant::kZ] < guard.ground_z)
    fail("initial_state/z", initial_state[plant::kZ], "starts below divergence/ground_z");
  return errors;
}

}  // namespace ladrc::simulation
