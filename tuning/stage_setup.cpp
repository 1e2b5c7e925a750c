#include "tuning/stage_setup.hpp"

#include "config/input_error.hpp"
#include "simulation/noise_table.hpp"

namespace ladrc::tuning {

std::unique_ptr<objectives::StageObjective> make_stage_objective(const config::Job& job, const config::StageSpec& spec,
                                                                 const objectives::LadrcGainSet& base, int threads) {
  std::vector<objectives::StageScenario> scenarios;
  try {
    for (const config::StageScenarioSpec& s : spec.scenarios) {
      scenarios.push_back({s.name, simulation::prepare_scenario(s.scenario, s.plant), s.weight});
    }
  } catch (const std::invalid_argument& e) {
    throw config::InputError(job.source + ": stage " + spec.name + ": " + e.what());
  }
  std::vector<objectives::TunedGain> tuned;
  for (control::Loop l : spec.loops) {
    for (int f = 0; f < 3; ++f) tuned.push_back({l, static_cast<objectives::GainField>(f)});
  }
  return std::make_unique<objectives::StageObjective>(job.plant, base, std::move(tuned), std::move(scenarios),
                                                      spec.cost, spec.ensemble, spec.constraints, job.eso, threads);
}

optimizer::BoxScaling stage_box(const config::StageSpec& stage) {
  std::vector<double> lower, upper;
  std::vector<optimizer::Scaling> scaling;
  for (control::Loop l : stage.loops) {
    for (const config::ParameterBox& b : stage.boxes[control::loop_index(l)]) {
      lower.push_back(b.lower);
      upper.push_back(b.upper);
      scaling.push_back(b.scaling);
    }
  }
  return optimizer::BoxScaling(lower, upper, scaling);
}

std::uint64_t stage_seed(std::uint64_t job_seed, std::size_t stage_index) {
  return simulation::mix64(job_seed ^ simulation::mix64(static_cast<std::uint64_t>(stage_index) + 1));
}

}  // namespace ladrc::tuning
