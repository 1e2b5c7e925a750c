// Speed of the simulator core (issue 6's fixed benchmark names):
//   BM_PlantStep         one RK4 step of the plant
//   BM_ClosedLoopStep    one control period of the nine-loop LADRC cascade with measurement
//                        noise and the fault processor, plus the plant (noisy rotor-fault
//                        hover, measured over whole rollouts)
//   BM_RolloutBatch      many rollouts of one batch through the tuner's batch objective, which
//                        flies them in lane groups of 8 (simulation/batched_rollout.hpp, structure
//                        of arrays, vectorised sin/cos); ns_per_rollout_step counter
//   BM_ClosedLoopStepLanes  BM_ClosedLoopStep's flight, 8 rollouts in one lane group: the same
//                        period per rollout in the batched form
//   BM_BatchEvaluate     the tuner's batch: 100 candidate gain sets on a 20 s scenario, at 1
//                        and 2 threads; items per second = rollouts per second

#include <benchmark/benchmark.h>

#include "config/gains_file.hpp"
#include "config/scenario_loader.hpp"
#include "objectives/controller_setup.hpp"
#include "objectives/stage_objective.hpp"
#include "simulation/batched_rollout.hpp"
#include "simulation/closed_loop.hpp"

namespace {

using namespace ladrc;

simulation::PreparedScenario prepared(const char* name, bool fault_processor) {
  config::LoadedScenario loaded =
      config::load_scenario(std::string(LADRC_SOURCE_DIR "/configs/scenarios/") + name + ".json");
  loaded.scenario.fault_processor.enabled = fault_processor;
  return simulation::prepare_scenario(loaded.scenario, loaded.plant);
}

void BM_PlantStep(benchmark::State& state) {
  const plant::QuadrotorParams p;
  const plant::QuadrotorPlant model(p);
  plant::StateVector x = plant::StateVector::Zero();
  x[plant::kPhi] = 0.1;
  x[plant::kDtheta] = 0.2;
  const double w = p.hover_rotor_speed();
  const plant::HeldInputs held = model.hold(plant::RotorVector(w * 1.001, w, w * 0.999, w), plant::RotorVector::Ones());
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

void per_step_counter(benchmark::State& state, long steps) {
  state.SetItemsProcessed(steps);
  state.counters["ns_per_rollout_step"] =
      benchmark::Counter(static_cast<double>(steps) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <class Controller>
void fly_repeatedly(benchmark::State& state, const simulation::PreparedScenario& p, const Controller& controller) {
  long steps = 0;
  for (auto _ : state) {
    const simulation::RolloutMetrics m = simulation::fly(p, controller);
    benchmark::DoNotOptimize(m.channels[0].itae);
    steps += m.steps;
  }
  per_step_counter(state, steps);
}

void BM_ClosedLoopStep(benchmark::State& state) {
  const simulation::PreparedScenario p = prepared("paper_rotor_fault", true);
  fly_repeatedly(state, p, objectives::make_ladrc_cascade(p.nominal, config::hand_picked_gains().ladrc));
}
BENCHMARK(BM_ClosedLoopStep)->Unit(benchmark::kMillisecond);

void BM_ClosedLoopStepLanes(benchmark::State& state) {
  const simulation::PreparedScenario p = prepared("paper_rotor_fault", true);
  const auto cascade = objectives::make_ladrc_cascade(p.nominal, config::hand_picked_gains().ladrc);
  std::vector<control::LadrcCascade<double>> cascades(simulation::kRolloutLanes, cascade);
  std::vector<simulation::RolloutMetrics> out(cascades.size());
  long steps = 0;
  for (auto _ : state) {
    simulation::fly_lanes(p, cascades, out);
    benchmark::DoNotOptimize(out[0].channels[0].itae);
    for (const auto& m : out) steps += m.steps;
  }
  per_step_counter(state, steps);
}
BENCHMARK(BM_ClosedLoopStepLanes)->Unit(benchmark::kMillisecond);

void BM_ClosedLoopStepPid(benchmark::State& state) {
  const simulation::PreparedScenario p = prepared("paper_rotor_fault", false);
  fly_repeatedly(state, p, objectives::make_pid_cascade(p.nominal, config::hand_picked_gains().pid));
}
BENCHMARK(BM_ClosedLoopStepPid)->Unit(benchmark::kMillisecond);

// 100 gain sets spread around the hand-picked ones, as a swarm would propose them.
objectives::StageObjective batch_stage(int threads) {
  std::vector<objectives::StageScenario> scenarios;
  scenarios.push_back({"paper_hover_noise", prepared("paper_hover_noise", false), 1.0});
  std::vector<objectives::TunedGain> tuned;
  for (control::Loop l : {control::Loop::kX, control::Loop::kVx, control::Loop::kTheta}) {
    for (int f = 0; f < 3; ++f) tuned.push_back({l, static_cast<objectives::GainField>(f)});
  }
  return objectives::StageObjective(plant::QuadrotorParams{}, config::hand_picked_gains().ladrc, tuned,
                                    std::move(scenarios), objectives::CostSpec{}, objectives::EnsembleSpec{}, {},
                                    control::EsoDiscretisation::kZeroOrderHold, threads);
}

Eigen::MatrixXd candidates(const objectives::StageObjective& stage, int n) {
  const std::vector<double> centre = stage.point_of(config::hand_picked_gains().ladrc);
  Eigen::MatrixXd points(static_cast<Eigen::Index>(centre.size()), n);
  for (int j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < centre.size(); ++i) {
      // A deterministic spread of factors in [0.7, 1.4].
      points(static_cast<Eigen::Index>(i), j) =
          centre[i] * (0.7 + 0.7 * ((j * 7 + static_cast<int>(i) * 3) % 11) / 10.0);
    }
  }
  return points;
}

void BM_RolloutBatch(benchmark::State& state) {
  const objectives::StageObjective stage = batch_stage(1);
  const Eigen::MatrixXd points = candidates(stage, static_cast<int>(state.range(0)));
  std::vector<double> costs(static_cast<std::size_t>(points.cols()));
  long steps = 0;
  for (auto _ : state) {
    stage.evaluate(points, costs);
    benchmark::DoNotOptimize(costs.data());
    steps += points.cols() * stage.scenarios()[0].prepared.steps;  // an upper bound if any diverged
  }
  per_step_counter(state, steps);
}
BENCHMARK(BM_RolloutBatch)->Arg(8)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_BatchEvaluate(benchmark::State& state) {
  const objectives::StageObjective stage = batch_stage(static_cast<int>(state.range(0)));
  const Eigen::MatrixXd points = candidates(stage, 100);
  std::vector<double> costs(100);
  for (auto _ : state) {
    stage.evaluate(points, costs);
    benchmark::DoNotOptimize(costs.data());
  }
  state.SetItemsProcessed(state.iterations() * 100);
}
BENCHMARK(BM_BatchEvaluate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
