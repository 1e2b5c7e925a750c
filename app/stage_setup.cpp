#include "app/stage_setup.hpp"

#include "app/input_error.hpp"
#include "objectives/noise_table.hpp"

namespace ladrc::app {

std::unique_ptr<objectives::StageObjective> make_stage_objective(const Job& job, const StageSpec& spec,
                                                                 const objectives::LadrcGainSet& base, int threads) {
  std::vector<objectives::StageScenario> scenarios;
  try {
    for (const StageScenarioSpec& s : spec.scenarios) {
      scenarios.push_back({s.name, objectives::prepare_scenario(s.scenario, s.plant), s.weight});
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(job.source + ": stage " + spec.name + ": " + e.what());
  }
  std::vector<objectives::TunedGain> tuned;
  for (control::Loop l : spec.loops) {
    for (int f = 0; f < 3; ++f) tuned.push_back({l, static_cast<objectives::GainField>(f)});
  }
  return std::make_unique<objectives::StageObjective>(job.plant, base, std::move(tuned), std::move(scenarios),
                                                      spec.cost, spec.ensemble, spec.constraints, job.eso, threads);
}

optimizer::BoxScaling stage_box(const StageSpec& stage) {
  std::vector<double> lower, upper;
  std::vector<optimizer::Scaling> scaling;
  for (control::Loop l : stage.loops) {
    for (const ParameterBox& b : stage.boxes[control::loop_index(l)]) {
      lower.push_back(b.lower);
      upper.push_back(b.upper);
      scaling.push_back(b.scaling);
    }
  }
  return optimizer::BoxScaling(lower, upper, scaling);
}

std::uint64_t stage_seed(std::uint64_t job_seed, std::size_t stage_index) {
  return objectives::mix64(job_seed ^ objectives::mix64(static_cast<std::uint64_t>(stage_index) + 1));
}

}  // namespace ladrc::app
