#pragma once
// The measurement delay of docs/model.md ("Motors and delay"): the controller at period k acts
// on y_{k-d}, and on y_0 while k < d. One fixed ring of the last d + 1 measurements, y_k in slot
// k mod (d + 1), for the scalar loop (M = control::Measurement<double>) and the lane flight
// (M = control::Measurement<lanes::Lanes>), so that both read the same slot.

#include <algorithm>
#include <array>
#include <cstddef>

#include "plant/quadrotor_params.hpp"

namespace ladrc::simulation {

template <class M>
class MeasurementDelay {
 public:
  explicit MeasurementDelay(int delay) : delay_(delay) {}

  bool delayed() const { return delay_ > 0; }
  // Keeps y_k; a no-op without delay.
  void store(int k, const M& y) {
    if (delay_ > 0) slots_[slot(k)] = y;
  }
  // What the controller sees at period k: y_{max(k-d, 0)}, or `now` (y_k) without delay.
  const M& seen(int k, const M& now) const { return delay_ > 0 ? slots_[slot(std::max(k - delay_, 0))] : now; }
  // Every slot in use, for copying one lane's history into another.
  template <class F>
  void for_each_slot(F&& f) {
    for (int i = 0; i <= delay_ && delay_ > 0; ++i) f(slots_[static_cast<std::size_t>(i)]);
  }

 private:
  std::size_t slot(int k) const { return static_cast<std::size_t>(k % (delay_ + 1)); }

  int delay_;
  std::array<M, plant::kMaxMeasurementDelay + 1> slots_{};
};

}  // namespace ladrc::simulation
