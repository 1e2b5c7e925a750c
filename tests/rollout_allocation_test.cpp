// The rollout's hot loop allocates nothing: global operator new is counted while a prepared
// scenario is flown, for both controllers and with the null recorder.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "config/gains_file.hpp"
#include "config/scenario_loader.hpp"
#include "objectives/controller_setup.hpp"
#include "simulation/batched_rollout.hpp"
#include "simulation/closed_loop.hpp"
#include "test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Replacing the global allocation functions counts every allocation in this test binary.
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
// Every form is replaced so that no block is allocated by one allocator and freed by
// another (std::stable_sort's temporary buffer uses the nothrow form; ASan reports the
// mismatch when only the plain one is replaced).
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace ladrc::objectives {
namespace {

template <class Controller>
long allocations_while_flying(const simulation::PreparedScenario& p, const Controller& controller,
                              simulation::RolloutMetrics& out) {
  const long before = g_allocations.load();
  out = simulation::fly(p, controller);
  return g_allocations.load() - before;
}

TEST(RolloutAllocation, FlyingAPreparedScenarioAllocatesNothing) {
  // The noisiest, longest scenario with a fault: every branch of the loop is taken.
  const config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_ellipse_fault.json"));
  const simulation::PreparedScenario p = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  const auto ladrc = make_ladrc_cascade(loaded.plant, config::hand_picked_gains().ladrc);
  const auto pid = make_pid_cascade(loaded.plant, config::hand_picked_gains().pid);
  simulation::RolloutMetrics m;
  EXPECT_EQ(allocations_while_flying(p, ladrc, m), 0);
  EXPECT_EQ(m.steps, p.steps);
  EXPECT_EQ(allocations_while_flying(p, pid, m), 0);
  EXPECT_EQ(m.steps, p.steps);
}

TEST(RolloutAllocation, FlyingLanesAllocatesNothing) {
  // Noise, a fault, the fault processor, and one lane that diverges early (masked after).
  config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_ellipse_fault.json"));
  loaded.scenario.fault_processor.enabled = true;
  const simulation::PreparedScenario p = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  LadrcGainSet unstable = config::hand_picked_gains().ladrc;
  for (control::Loop l : {control::Loop::kTheta, control::Loop::kPhi}) {
    unstable[control::loop_index(l)].b0 *= 0.1;
    unstable[control::loop_index(l)].w0 *= 0.3;
    unstable[control::loop_index(l)].wc *= 1.5;
  }
  control::LadrcCascade<double> cascades[simulation::kRolloutLanes];
  for (int l = 0; l < simulation::kRolloutLanes; ++l) {
    cascades[l] = make_ladrc_cascade(loaded.plant, l == 2 ? unstable : config::hand_picked_gains().ladrc);
  }
  simulation::RolloutMetrics out[simulation::kRolloutLanes];
  const long before = g_allocations.load();
  simulation::fly_lanes(p, cascades, out);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(out[2].diverged);
  EXPECT_EQ(out[0].steps, p.steps);
}

TEST(RolloutAllocation, CounterSeesAnAllocation) {
  // The check above could not fail if the counter were not wired in.
  const long before = g_allocations.load();
  auto* volatile p = new int(3);
  delete p;
  EXPECT_EQ(g_allocations.load() - before, 1);
}

}  // namespace
}  // namespace ladrc::objectives
