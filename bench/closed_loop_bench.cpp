// Speed of the simulator core: one plant RK4 step, and one closed-loop period (measurement
// noise, nine LADRC or PID loops, inverse mixer, fault schedule, plant) measured over whole
// rollouts of the noisy rotor-fault hover. (The fault processor of issue 3 is not in yet.)

#include <benchmark/benchmark.h>

#include "app/gains_file.hpp"
#include "app/scenario_loader.hpp"
#include "objectives/closed_loop.hpp"
#include "objectives/controller_setup.hpp"

namespace {

using namespace ladrc;

void BM_PlantStep(benchmark::State& state) {
  const plant::QuadrotorParams p;
  const plant::QuadrotorPlant model(p);
  plant::StateVector x = plant::StateVector::Zero();
  x[plant::kPhi] = 0.1;
  x[plant::kDtheta] = 0.2;
  const double w = p.hover_rotor_speed();
  const plant::HeldInputs held =
      model.hold(plant::RotorVector(w * 1.001, w, w * 0.999, w), plant::RotorVector::Ones());
  const plant::Disturbances none;
  double t = 0.0;
  for (auto _ : state) {
    model.step(x, t, held, none);
    benchmark::DoNotOptimize(x);
    t += p.sample_time;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlantStep);

template <class MakeController>
void fly_per_step(benchmark::State& state, MakeController make) {
  const app::LoadedScenario loaded = app::load_scenario(LADRC_SOURCE_DIR "/configs/scenarios/paper_rotor_fault.json");
  const objectives::PreparedScenario p = objectives::prepare_scenario(loaded.scenario, loaded.plant);
  const auto controller = make(loaded.plant);
  long steps = 0;
  for (auto _ : state) {
    const objectives::RolloutMetrics m = objectives::fly(p, controller);
    benchmark::DoNotOptimize(m.channels[0].itae);
    steps += m.steps;
  }
  state.SetItemsProcessed(steps);
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ClosedLoopStep(benchmark::State& state) {
  fly_per_step(state, [](const plant::QuadrotorParams& p) {
    return objectives::make_ladrc_cascade(p, app::hand_picked_gains().ladrc);
  });
}
BENCHMARK(BM_ClosedLoopStep)->Unit(benchmark::kMillisecond);

void BM_ClosedLoopStepPid(benchmark::State& state) {
  fly_per_step(state, [](const plant::QuadrotorParams& p) {
    return objectives::make_pid_cascade(p, app::hand_picked_gains().pid);
  });
}
BENCHMARK(BM_ClosedLoopStepPid)->Unit(benchmark::kMillisecond);

}  // namespace
