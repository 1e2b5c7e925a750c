#pragma once
// The objective of one tuning stage: a vector of the stage's LADRC gains in, the aggregated
// cost of flying every scenario of the stage out. It is the batch evaluator of the tuner:
// a batch of candidate gain sets is flown as (candidate x scenario) rollouts in parallel
// (parallel/parallel_for.hpp, dynamically scheduled because diverging rollouts end early).
//
// Determinism: every rollout is a pure function of (gains, prepared scenario) — noise is
// realised before the first rollout — and per-scenario costs are aggregated in a fixed
// order after the parallel loop, so a batch's costs are the same on any thread count.

#include <Eigen/Core>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "control/enum_names.hpp"
#include "control/ladrc_gains.hpp"
#include "control/loops.hpp"
#include "objectives/controller_setup.hpp"
#include "objectives/cost.hpp"
#include "objectives/ensemble.hpp"
#include "simulation/prepared_scenario.hpp"
#include "simulation/rollout_metrics.hpp"

namespace ladrc::objectives {

enum class GainField : int { kB0 = 0, kW0 = 1, kWc = 2 };
// Gains files and job bounds key each gain so ("b0": ..., "w0": ..., "wc": ...).
inline constexpr control::EnumNames<GainField, 3> kGainFieldNames{
    {{GainField::kB0, "b0"}, {GainField::kW0, "w0"}, {GainField::kWc, "wc"}}};
static_assert(control::lists_in_enumerator_order(kGainFieldNames), "one name per gain, in enumerator order");
constexpr const char* gain_field_name(GainField f) { return control::name_of(kGainFieldNames, f); }

// The member each GainField names, indexed by GainField (kGainFieldNames's order).
inline constexpr double control::LadrcGains<double>::*kGainMember[] = {
    &control::LadrcGains<double>::b0, &control::LadrcGains<double>::w0, &control::LadrcGains<double>::wc};
static_assert(std::size(kGainMember) == kGainFieldNames.size(), "one member per gain field");

inline double& field_of(control::LadrcGains<double>& g, GainField f) { return g.*kGainMember[static_cast<int>(f)]; }
inline double field_of(const control::LadrcGains<double>& g, GainField f) {
  return g.*kGainMember[static_cast<int>(f)];
}

struct TunedGain {
  control::Loop loop;
  GainField field;
};

// ADRC-aware limits on a candidate, scored as a penalty above any divergence (the point is
// never flown): the observer no slower than k times its controller, and an inner loop at
// least k times faster than the outer loop it serves. 0 switches a rule off.
struct StageConstraints {
  double w0_over_wc_min = 0.0;
  double inner_over_outer_min = 0.0;

  std::vector<std::string> validate() const;
};

struct StageScenario {
  std::string name;
  simulation::PreparedScenario prepared;
  double weight = 1.0;
};

class StageObjective {
 public:
  StageObjective(plant::QuadrotorParams nominal, LadrcGainSet base, std::vector<TunedGain> tuned,
                 std::vector<StageScenario> scenarios, CostSpec cost, EnsembleSpec ensemble,
                 StageConstraints constraints, control::EsoDiscretisation eso, int threads);

  std::size_t dim() const { return tuned_.size(); }
  const std::vector<TunedGain>& tuned() const { return tuned_; }
  const std::vector<StageScenario>& scenarios() const { return scenarios_; }
  const LadrcGainSet& base() const { return base_; }

  // The base gains with the stage's gains replaced by x (x.size() == dim()).
  LadrcGainSet gains_at(std::span<const double> x) const;
  // The stage's gains read out of a full set, in tuned() order.
  std::vector<double> point_of(const LadrcGainSet& gains) const;

  // Sum of relative violations of the constraints; 0 when all hold.
  double constraint_violation(const LadrcGainSet& gains) const;
  // Cost of one scenario (index into scenarios()), constraints ignored.
  double scenario_cost(const LadrcGainSet& gains, std::size_t scenario) const;
  // Cost per scenario (serial), constraints ignored.
  std::vector<double> scenario_costs(const LadrcGainSet& gains) const;
  // The stage cost: constraint penalty, else the ensemble aggregate of scenario_costs().
  double cost(const LadrcGainSet& gains) const;
  std::vector<simulation::RolloutMetrics> metrics(const LadrcGainSet& gains) const;

  // One cost per column of `points` (dim() x n, user coordinates), in parallel. If
  // `scenario_costs_out` is not empty (n x scenarios().size(), candidate-major) it receives
  // each flight's cost; candidates that break a constraint are not flown and get 0 there.
  void evaluate(const Eigen::MatrixXd& points, std::span<double> costs,
                std::span<double> scenario_costs_out = {}) const;

  // evaluate() in two halves, so that the rollouts of one batch can be flown by several
  // processes (cluster/mpi_tune_cluster.cpp) and still aggregated exactly as here. Pair p of a batch of n
  // points is (candidate p / S, scenario p % S), S = scenarios().size(): the layout of
  // scenario_costs_out. fly_pairs writes the rollout cost of pairs [first, last) to
  // out[0 .. last - first), in parallel (0 for a candidate that breaks a constraint: it is
  // not flown); the exception of the lowest failing rollout task is rethrown after the loop.
  void fly_pairs(const Eigen::MatrixXd& points, std::size_t first, std::size_t last, std::span<double> out) const;
  // The n batch costs from all n * S pair costs, in a fixed order.
  void aggregate(const Eigen::MatrixXd& points, std::span<const double> pair_costs, std::span<double> costs) const;

 private:
  plant::QuadrotorParams nominal_;
  LadrcGainSet base_;
  std::vector<TunedGain> tuned_;
  std::vector<StageScenario> scenarios_;
  std::vector<double> weights_;
  CostSpec cost_;
  EnsembleSpec ensemble_;
  StageConstraints constraints_;
  control::EsoDiscretisation eso_;
  int threads_;
};

}  // namespace ladrc::objectives
