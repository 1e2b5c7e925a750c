#include "tuning/stage_guard.hpp"

#include <utility>

#include "tuning/stage_setup.hpp"

namespace ladrc::tuning {

StageGuard::StageGuard(const objectives::StageObjective& objective, std::vector<double> own_references,
                       std::vector<objectives::GuardedFlight> earlier, double weight, int threads, double scale)
    : objective_(objective),
      own_references_(std::move(own_references)),
      earlier_(std::move(earlier), weight, threads),
      weight_(weight),
      scale_(scale) {}

double StageGuard::own_penalty(std::span<const double> scenario_costs) const {
  return own_references_.empty() ? 0.0
                                 : objectives::regression_penalty(scenario_costs, own_references_, weight_, scale_);
}

double StageGuard::cost(const objectives::LadrcGainSet& gains, double stage_cost) const {
  if (objective_.constraint_violation(gains) > 0.0) return stage_cost;
  return stage_cost + own_penalty(objective_.scenario_costs(gains)) + earlier_.penalty(gains, scale_);
}

void StageGuard::apply_to_batch(const Eigen::MatrixXd& points, std::span<double> costs,
                                std::span<const double> flight_costs, double best) const {
  if (needs_flight_costs()) {
    const std::size_t per_candidate = objective_.scenarios().size();
    for (std::size_t j = 0; j < costs.size(); ++j)
      costs[j] += own_penalty(flight_costs.subspan(j * per_candidate, per_candidate));
  }
  earlier_.apply_to_batch(objective_, points, costs, best, scale_);
}

JobGuard::JobGuard(const config::Job& job, const std::vector<std::size_t>& stages, int threads)
    : weight_(job.no_regression_weight), threads_(threads) {
  if (weight_ <= 0.0) return;
  for (std::size_t index : stages) {
    objectives_.push_back(make_stage_objective(job, job.stages[index], job.initial_gains, threads));
    const objectives::StageObjective& stage = *objectives_.back();
    const std::vector<double> references = stage.scenario_costs(job.initial_gains);
    for (std::size_t s = 0; s < references.size(); ++s)
      flights_.push_back({&stage, s, references[s], job.stages[index].name + "/" + stage.scenarios()[s].name});
    flights_up_to_.push_back(flights_.size());
  }
}

StageGuard JobGuard::for_stage(std::size_t position, const objectives::StageObjective& objective, double scale) const {
  if (flights_up_to_.empty()) return StageGuard(objective, {}, {}, weight_, threads_, scale);
  const std::size_t begin = position == 0 ? 0 : flights_up_to_[position - 1];
  const std::size_t end = flights_up_to_[position];
  std::vector<double> own_references;
  for (std::size_t f = begin; f < end; ++f) own_references.push_back(flights_[f].reference);
  return StageGuard(objective, std::move(own_references),
                    std::vector<objectives::GuardedFlight>(flights_.begin(), flights_.begin() + std::ptrdiff_t(begin)),
                    weight_, threads_, scale);
}

}  // namespace ladrc::tuning
