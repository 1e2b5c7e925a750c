#pragma once
// Partial rotor loss (paper 3.3, (3.6)): rotor i delivers alpha_i of its commanded thrust
// and torque, U' = P P_A w^2 with P = diag(alpha). Events switch alpha at given times.

#include <array>
#include <string>
#include <vector>

namespace ladrc::plant {

struct RotorFault {
  int rotor = 1;       // 1..4, as the paper numbers them
  double alpha = 1.0;  // effectiveness from `start` on: 1 healthy, 0.8 = 20 % loss
  double start = 0.0;  // [s]
};

class RotorFaultSchedule {
 public:
  static constexpr int kCapacity = 16;

  // Throws std::invalid_argument past kCapacity (a configuration error).
  void add(const RotorFault& fault);
  int size() const { return count_; }
  const RotorFault& operator[](int i) const { return faults_[i]; }

  // Effectiveness in force at time t. Later events override earlier ones on the same rotor
  // when both have started (events are kept in the order given, sorted by start).
  std::array<double, 4> effectiveness(double t) const {
    std::array<double, 4> alpha{1.0, 1.0, 1.0, 1.0};
    for (int i = 0; i < count_; ++i) {
      if (t >= faults_[i].start) alpha[faults_[i].rotor - 1] = faults_[i].alpha;
    }
    return alpha;
  }

  std::vector<std::string> validate() const;

 private:
  std::array<RotorFault, kCapacity> faults_{};
  int count_ = 0;
};

}  // namespace ladrc::plant
