#include "plant/disturbance.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ladrc::plant {

void Disturbances::add(const DisturbanceComponent& component) {
  if (count_ >= kCapacity) {
    throw std::invalid_argument("disturbances: at most " + std::to_string(kCapacity) + " components are supported");
  }
  components_[count_++] = component;
}

double Disturbances::value(const DisturbanceComponent& c, double t) {
  switch (c.kind) {
    case DisturbanceKind::kConstant:
      return c.amplitude;
    case DisturbanceKind::kStep:
      return t >= c.start ? c.amplitude : 0.0;
    case DisturbanceKind::kPulse:
      return (t >= c.start && t < c.start + c.duration) ? c.amplitude : 0.0;
    case DisturbanceKind::kSine:
      return t >= c.start ? c.amplitude * std::sin(c.omega * (t - c.start) + c.phase) : 0.0;
  }
  return 0.0;
}

std::vector<std::string> Disturbances::validate() const {
  std::vector<std::string> errors;
  for (int i = 0; i < count_; ++i) {
    const DisturbanceComponent& c = components_[i];
    auto fail = [&](const char* field, double v, const char* rule) {
      std::ostringstream m;
      m << "disturbances/" << i << "/" << field << ": " << rule << ", got " << v;
      errors.push_back(m.str());
    };
    if (!std::isfinite(c.amplitude)) fail("amplitude", c.amplitude, "must be finite");
    if (!std::isfinite(c.start) || c.start < 0.0) fail("start", c.start, "must be a finite time >= 0");
    if (c.kind == DisturbanceKind::kPulse && (!std::isfinite(c.duration) || c.duration <= 0.0))
      fail("duration", c.duration, "must be a positive finite time");
    if (c.kind == DisturbanceKind::kSine && (!std::isfinite(c.omega) || c.omega < 0.0))
      fail("omega", c.omega, "must be a finite frequency >= 0");
    if (c.kind == DisturbanceKind::kSine && !std::isfinite(c.phase)) fail("phase", c.phase, "must be finite");
  }
  return errors;
}

}  // namespace ladrc::plant
