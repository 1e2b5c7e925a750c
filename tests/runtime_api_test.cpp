// The installed runtime's API as a flight-stack engineer meets it (docs/integration.md):
// included as <ladrc/control/...>, periods that cannot throw, a measurement by name. That an
// ignored configure() result is diagnosed is checked by compiling tests/compile/ (ctest
// Runtime.ConfigureResult*Compiles).

#include <gtest/gtest.h>

#include <array>
#include <ladrc/control/runtime.hpp>
#include <ladrc/control/tuned_cascade.hpp>
#include <type_traits>
#include <utility>

namespace ladrc {
namespace {

template <class T>
void expect_periods_noexcept() {
  using namespace control;
  static_assert(noexcept(std::declval<const LadrcCascade<T>&>().step(std::declval<typename LadrcCascade<T>::State&>(),
                                                                     std::declval<const Measurement<T>&>(),
                                                                     std::declval<const Setpoint<T>&>())));
  static_assert(noexcept(std::declval<const LadrcCascade<T>&>().initial_state(std::declval<const Measurement<T>&>())));
  static_assert(noexcept(std::declval<const PidCascade<T>&>().step(std::declval<typename PidCascade<T>::State&>(),
                                                                   std::declval<const Measurement<T>&>(),
                                                                   std::declval<const Setpoint<T>&>())));
  static_assert(noexcept(std::declval<const FaultProcessor<T>&>().step(std::declval<FaultProcessorState<T>&>(),
                                                                       std::declval<const Measurement<T>&>(),
                                                                       std::declval<const std::array<T, 4>&>())));
  static_assert(
      noexcept(std::declval<const Ladrc<T, 2>&>().step(std::declval<typename Ladrc<T, 2>::State&>(), T{}, T{})));
}

TEST(RuntimeApi, EveryPeriodStepIsNoexceptInFloatAndDouble) {
  expect_periods_noexcept<float>();
  expect_periods_noexcept<double>();
  SUCCEED();  // the static_asserts above are the test
}

TEST(RuntimeApi, MeasurementFromStateNamesTheSignalsInThePlantStateOrder) {
  std::array<double, 12> state{};
  for (int i = 0; i < 12; ++i) state[i] = 10.0 + i;
  const control::Measurement<double> y = control::measurement_from_state(state);
  const std::array<double, 12> by_name = {y.phi, y.dphi, y.theta, y.dtheta, y.psi, y.dpsi,
                                          y.x,   y.dx,   y.y,     y.dy,     y.z,   y.dz};
  EXPECT_EQ(by_name, state);
  static_assert(sizeof(control::Measurement<float>) == 12 * sizeof(float));
}

}  // namespace
}  // namespace ladrc
