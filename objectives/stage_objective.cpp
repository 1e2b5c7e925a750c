#include "objectives/stage_objective.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "objectives/lane_group_cost.hpp"
#include "parallel/parallel_for.hpp"
#include "simulation/batched_rollout.hpp"
#include "simulation/closed_loop.hpp"

namespace ladrc::objectives {
namespace {

// (outer, inner) pairs of the cascades of DESIGN.md section 3.
constexpr std::pair<control::Loop, control::Loop> kCascadePairs[] = {{control::Loop::kX, control::Loop::kVx},
                                                                     {control::Loop::kVx, control::Loop::kTheta},
                                                                     {control::Loop::kY, control::Loop::kVy},
                                                                     {control::Loop::kVy, control::Loop::kPhi},
                                                                     {control::Loop::kZ, control::Loop::kVz}};

}  // namespace

std::vector<std::string> StageConstraints::validate() const {
  std::vector<std::string> errors;
  for (auto [name, v] :
       {std::pair{"w0_over_wc_min", w0_over_wc_min}, std::pair{"inner_over_outer_min", inner_over_outer_min}}) {
    if (!std::isfinite(v) || v < 0.0) {
      std::ostringstream m;
      m << name << ": must be a finite ratio >= 0 (0 = off), got " << v;
      errors.push_back(m.str());
    }
  }
  return errors;
}

StageObjective::StageObjective(plant::QuadrotorParams nominal, LadrcGainSet base, std::vector<TunedGain> tuned,
                               std::vector<StageScenario> scenarios, CostSpec cost, EnsembleSpec ensemble,
                               StageConstraints constraints, control::EsoDiscretisation eso, int threads)
    : nominal_(nominal),
      base_(base),
      tuned_(std::move(tuned)),
      scenarios_(std::move(scenarios)),
      cost_(cost),
      ensemble_(ensemble),
      constraints_(constraints),
      eso_(eso),
      threads_(parallel::thread_count(threads)) {
  if (tuned_.empty()) throw std::invalid_argument("stage tunes no gain");
  if (scenarios_.empty()) throw std::invalid_argument("stage has no scenario");
  for (const StageScenario& s : scenarios_) weights_.push_back(s.weight);
}

LadrcGainSet StageObjective::gains_at(std::span<const double> x) const {
  LadrcGainSet g = base_;
  for (std::size_t i = 0; i < tuned_.size(); ++i)
    field_of(g[control::loop_index(tuned_[i].loop)], tuned_[i].field) = x[i];
  return g;
}

std::vector<double> StageObjective::point_of(const LadrcGainSet& gains) const {
  std::vector<double> x;
  LadrcGainSet copy = gains;
  for (const TunedGain& t : tuned_) x.push_back(field_of(copy[control::loop_index(t.loop)], t.field));
  return x;
}

double StageObjective::constraint_violation(const LadrcGainSet& g) const {
  double violation = 0.0;
  auto in_stage = [&](control::Loop l) {
    for (const TunedGain& t : tuned_) {
      if (t.loop == l) return true;
    }
    return false;
  };
  if (constraints_.w0_over_wc_min > 0.0) {
    for (control::Loop l : control::kAllLoops) {
      if (!in_stage(l)) continue;
      const auto& gl = g[control::loop_index(l)];
      const double need = constraints_.w0_over_wc_min * gl.wc;
      if (gl.w0 < need) violation += (need - gl.w0) / need;
    }
  }
  if (constraints_.inner_over_outer_min > 0.0) {
    for (auto [outer, inner] : kCascadePairs) {
      if (!in_stage(outer) && !in_stage(inner)) continue;
      const double need = constraints_.inner_over_outer_min * g[control::loop_index(outer)].wc;
      const double have = g[control::loop_index(inner)].wc;
      if (have < need) violation += (need - have) / need;
    }
  }
  return violation;
}

double StageObjective::scenario_cost(const LadrcGainSet& gains, std::size_t scenario) const {
  return flight_cost(scenarios_[scenario].prepared, gains, eso_, cost_);
}

std::vector<double> StageObjective::scenario_costs(const LadrcGainSet& gains) const {
  std::vector<double> costs;
  for (std::size_t s = 0; s < scenarios_.size(); ++s) costs.push_back(scenario_cost(gains, s));
  return costs;
}

double StageObjective::cost(const LadrcGainSet& gains) const {
  const double violation = constraint_violation(gains);
  if (violation > 0.0) return cost_.divergence_penalty * (2.0 + violation);
  const std::vector<double> costs = scenario_costs(gains);
  return aggregate_costs(ensemble_, costs, weights_);
}

std::vector<simulation::RolloutMetrics> StageObjective::metrics(const LadrcGainSet& gains) const {
  std::vector<simulation::RolloutMetrics> out;
  for (const StageScenario& s : scenarios_)
    out.push_back(simulation::fly(s.prepared, make_ladrc_cascade(s.prepared.nominal, gains, eso_)));
  return out;
}

void StageObjective::evaluate(const Eigen::MatrixXd& points, std::span<double> costs,
                              std::span<double> scenario_costs_out) const {
  const std::size_t pairs = static_cast<std::size_t>(points.cols()) * scenarios_.size();
  if (!scenario_costs_out.empty() && scenario_costs_out.size() != pairs)
    throw std::invalid_argument("scenario_costs_out: wrong size");
  std::vector<double> own;
  if (scenario_costs_out.empty()) own.resize(pairs);
  const std::span<double> pair_costs = scenario_costs_out.empty() ? std::span<double>(own) : scenario_costs_out;
  fly_pairs(points, 0, pairs, pair_costs);
  aggregate(points, pair_costs, costs);
}

void StageObjective::fly_pairs(const Eigen::MatrixXd& points, std::size_t first, std::size_t last,
                               std::span<double> out) const {
  const std::size_t scenario_count = scenarios_.size();
  if (first > last || last > static_cast<std::size_t>(points.cols()) * scenario_count || out.size() < last - first)
    throw std::invalid_argument("fly_pairs: pair range out of the batch");
  if (first == last) return;
  // Only the candidates the range touches are set up; constraints are checked once each.
  const std::size_t first_candidate = first / scenario_count;
  const std::size_t candidate_count = (last - 1) / scenario_count - first_candidate + 1;
  std::vector<LadrcGainSet> candidates(candidate_count);
  std::vector<double> violation(candidate_count);
  for (std::size_t c = 0; c < candidate_count; ++c) {
    const auto column = static_cast<Eigen::Index>(first_candidate + c);
    candidates[c] = gains_at(std::span<const double>(points.col(column).data(), dim()));
    violation[c] = constraint_violation(candidates[c]);
  }
  // Candidates that break a constraint are not flown. For each scenario, the range's other
  // candidates form lane groups of kRolloutLanes in index order, flown together
  // (simulation/batched_rollout.hpp): a lane's cost is the candidate's cost flown alone, so
  // neither the grouping (which follows the range) nor the thread count changes a result.
  // One task per (scenario, group).
  struct Group {
    std::size_t scenario, begin, count;
  };
  std::vector<std::size_t> members;  // candidate offsets, grouped
  std::vector<Group> groups;
  const std::size_t lanes = static_cast<std::size_t>(simulation::kRolloutLanes);
  for (std::size_t s = 0; s < scenario_count; ++s) {
    std::size_t open = 0;
    for (std::size_t c = 0; c < candidate_count; ++c) {
      const std::size_t pair = (first_candidate + c) * scenario_count + s;
      if (pair < first || pair >= last) continue;
      if (violation[c] > 0.0) {
        out[pair - first] = 0.0;
        continue;
      }
      if (open == 0) groups.push_back({s, members.size(), 0});
      members.push_back(c);
      ++groups.back().count;
      open = (open + 1) % lanes;
    }
  }
  parallel::parallel_for(groups.size(), threads_, [&](std::size_t task) {
    const Group& g = groups[task];
    const LadrcGainSet* group[simulation::kRolloutLanes];
    double group_costs[simulation::kRolloutLanes];
    for (std::size_t i = 0; i < g.count; ++i) group[i] = &candidates[members[g.begin + i]];
    lane_group_costs(scenarios_[g.scenario].prepared, std::span<const LadrcGainSet* const>(group, g.count), eso_, cost_,
                     group_costs);
    for (std::size_t i = 0; i < g.count; ++i) {
      out[(first_candidate + members[g.begin + i]) * scenario_count + g.scenario - first] = group_costs[i];
    }
  });
}

void StageObjective::aggregate(const Eigen::MatrixXd& points, std::span<const double> pair_costs,
                               std::span<double> costs) const {
  const std::size_t scenario_count = scenarios_.size();
  const auto n = static_cast<std::size_t>(points.cols());
  if (pair_costs.size() != n * scenario_count || costs.size() != n)
    throw std::invalid_argument("aggregate: " + std::to_string(pair_costs.size()) + " pair costs for " +
                                std::to_string(n) + " points of " + std::to_string(scenario_count) + " scenarios");
  for (std::size_t j = 0; j < n; ++j) {
    const double violation =
        constraint_violation(gains_at(std::span<const double>(points.col(static_cast<Eigen::Index>(j)).data(), dim())));
    if (violation > 0.0) {
      costs[j] = cost_.divergence_penalty * (2.0 + violation);
      continue;
    }
    costs[j] = aggregate_costs(ensemble_, pair_costs.subspan(j * scenario_count, scenario_count), weights_);
  }
}

}  // namespace ladrc::objectives
