#include "tuning/stage_validation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "objectives/ensemble.hpp"
#include "objectives/lane_group_cost.hpp"
#include "parallel/parallel_for.hpp"

namespace ladrc::tuning {

ValidationStats validation_stats(std::span<const double> costs) {
  if (costs.empty()) throw std::invalid_argument("validation_stats: no cost");
  std::vector<double> sorted(costs.begin(), costs.end());
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (double c : costs) sum += c;  // input order: fixed, whatever flew the flights
  const auto n = sorted.size();
  // Nearest rank: the smallest cost with at least 90 % of the flights at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(n)));
  return {sum / static_cast<double>(n), sorted[std::max<std::size_t>(rank, 1) - 1], sorted.back(), sorted.front()};
}

StageValidation::StageValidation(const config::Job& job, const config::StageSpec& stage, int threads)
    : cost_(stage.cost), ensemble_(stage.ensemble), eso_(job.eso), threads_(threads) {
  const std::vector<std::uint64_t>& seeds = job.validation.noise_seeds;
  if (seeds.empty()) throw std::invalid_argument("StageValidation: no validation seed");
  // The entries in list order, each with its training flights.
  std::map<std::size_t, std::size_t> entry_of;  // StageScenarioSpec::entry -> entries_ index
  for (std::size_t i = 0; i < stage.scenarios.size(); ++i) {
    const config::StageScenarioSpec& flight = stage.scenarios[i];
    const auto [it, fresh] = entry_of.emplace(flight.entry, entries_.size());
    if (fresh) entries_.push_back({flight.scenario.name, 0.0, flight.scenario.noise.enabled(), {}, 0, 0});
    ValidationEntry& e = entries_[it->second];
    e.training.push_back(i);
    e.weight += flight.weight;
  }
  for (ValidationEntry& e : entries_) {
    const auto same_name = std::count_if(entries_.begin(), entries_.end(),
                                         [&](const ValidationEntry& o) { return o.scenario == e.scenario; });
    if (same_name > 1) e.scenario += "#entry=" + std::to_string(stage.scenarios[e.training.front()].entry);
  }
  for (ValidationEntry& e : entries_) {
    e.first = flights_.size();
    if (!e.unseen) {
      for (std::size_t i : e.training) flights_.push_back({stage.scenarios[i].scenario, stage.scenarios[i].plant});
    } else {
      // The entry's variants other than noise: its flights with the first flight's seed
      // (the variants are a cross product, seed outermost), each flown with every
      // validation seed. The scenario name, which keys the noise stream, is kept.
      const std::uint64_t first_seed = stage.scenarios[e.training.front()].scenario.noise.seed;
      for (std::uint64_t seed : seeds) {
        for (std::size_t i : e.training) {
          const config::StageScenarioSpec& flight = stage.scenarios[i];
          if (flight.scenario.noise.seed != first_seed) continue;
          flights_.push_back({flight.scenario, flight.plant});
          flights_.back().scenario.noise.seed = seed;
        }
      }
    }
    e.count = flights_.size() - e.first;
  }
}

std::vector<double> StageValidation::fly(std::span<const objectives::LadrcGainSet> gains) const {
  const std::size_t n = flights_.size();
  std::vector<double> costs(gains.size() * n);
  parallel::parallel_for(n, threads_, [&](std::size_t f) {
    const simulation::PreparedScenario flight = simulation::prepare_scenario(flights_[f].scenario, flights_[f].plant);
    for (std::size_t g = 0; g < gains.size(); ++g)
      costs[g * n + f] = objectives::flight_cost(flight, gains[g], eso_, cost_);
  });
  return costs;
}

std::vector<ValidationStats> StageValidation::entry_stats(std::span<const double> flight_costs) const {
  if (flight_costs.size() != flights_.size()) throw std::invalid_argument("entry_stats: one cost per flight expected");
  std::vector<ValidationStats> stats;
  for (const ValidationEntry& e : entries_) stats.push_back(validation_stats(flight_costs.subspan(e.first, e.count)));
  return stats;
}

double StageValidation::stage_cost(std::span<const ValidationStats> stats) const {
  std::vector<double> means, weights;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    means.push_back(stats[i].mean);
    weights.push_back(entries_[i].weight);
  }
  return objectives::aggregate_costs(ensemble_, means, weights);
}

std::vector<std::string> ValidationOutcome::seen_only() const {
  std::vector<std::string> names;
  for (const StageValidationOutcome& s : stages) {
    for (const ScenarioValidation& v : s.scenarios) {
      if (!v.unseen) names.push_back(s.stage + "/" + v.scenario);
    }
  }
  return names;
}

}  // namespace ladrc::tuning
