#pragma once
// The paper's Table 1 for control-layer tests that must not depend on plant/ (the runtime
// knows nothing of the plant). kWMax is a round test limit, not the plant's default.

#include "control/airframe.hpp"

namespace ladrc::testing::table1 {

constexpr double kMass = 1.731, kG = 9.7913, kArm = 0.225, kCt = 1.0792e-5, kCm = 1.8992e-7;
constexpr double kJx = 9.5065e-3, kJy = 1.0e-2, kJz = 1.658e-2, kTs = 0.01, kWMax = 1000.0;

// Table 1 as the controller's nominal model, in the scalar a test flies.
template <class T>
constexpr control::Airframe<T> airframe() {
  return {T(kMass), T(kG), T(kArm), T(kCt), T(kCm), T(kJx), T(kJy), T(kJz), T(kWMax)};
}

}  // namespace ladrc::testing::table1
