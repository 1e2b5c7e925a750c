#pragma once
// The paper's Table 1 for control-layer tests that must not depend on plant/ (the runtime
// knows nothing of the plant). kWMax is a round test limit, not the plant's default.

namespace ladrc::testing::table1 {

constexpr double kMass = 1.731, kG = 9.7913, kArm = 0.225, kCt = 1.0792e-5, kCm = 1.8992e-7;
constexpr double kJx = 9.5065e-3, kJy = 1.0e-2, kJz = 1.658e-2, kTs = 0.01, kWMax = 1000.0;

}  // namespace ladrc::testing::table1
