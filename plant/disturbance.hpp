#pragma once
// External disturbances W (paper (2.2)): accelerations added to the six second-order rows.
// A fixed-capacity list so that evaluating W(t) in the integrator never allocates.

#include <array>
#include <string>
#include <vector>

#include "plant/state.hpp"

namespace ladrc::plant {

// W1..W6 act on ddphi, ddtheta, ddpsi [rad/s^2] and ddx, ddy, ddz [m/s^2].
enum class DisturbanceChannel : int { kRoll = 0, kPitch, kYaw, kX, kY, kZ };

enum class DisturbanceKind : int {
  kConstant,  // amplitude for all t
  kStep,      // amplitude for t >= start
  kPulse,     // amplitude for start <= t < start + duration (the paper's "transient")
  kSine,      // amplitude sin(omega (t - start) + phase) for t >= start
};

struct DisturbanceComponent {
  DisturbanceChannel channel = DisturbanceChannel::kRoll;
  DisturbanceKind kind = DisturbanceKind::kConstant;
  double amplitude = 0.0;  // [rad/s^2] or [m/s^2] by channel
  double start = 0.0;      // [s]
  double duration = 0.0;   // [s], pulse only
  double omega = 0.0;      // [rad/s], sine only
  double phase = 0.0;      // [rad], sine only
};

class Disturbances {
 public:
  static constexpr int kCapacity = 32;

  // Throws std::invalid_argument past kCapacity: a configuration error, caught at load time.
  void add(const DisturbanceComponent& component);
  int size() const { return count_; }
  bool empty() const { return count_ == 0; }
  const DisturbanceComponent& operator[](int i) const { return components_[i]; }

  ForceVector evaluate(double t) const {
    ForceVector w = ForceVector::Zero();
    for (int i = 0; i < count_; ++i) w[static_cast<int>(components_[i].channel)] += value(components_[i], t);
    return w;
  }

  static double value(const DisturbanceComponent& c, double t);
  std::vector<std::string> validate() const;

 private:
  std::array<DisturbanceComponent, kCapacity> components_{};
  int count_ = 0;
};

}  // namespace ladrc::plant
