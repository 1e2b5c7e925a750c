#pragma once
// How a stage turns one cost per scenario into the single number it minimises.

#include <span>
#include <string>
#include <vector>

#include "control/enum_names.hpp"

namespace ladrc::objectives {

enum class Aggregate : int {
  kMean,   // weighted mean: the expected cost over the ensemble
  kWorst,  // largest weighted cost: robust to the worst member
  kCvar,   // conditional value at risk: weighted mean of the worst alpha of the weight
};
// Job files and gains.json spell the aggregation so ("aggregate": "cvar").
inline constexpr control::EnumNames<Aggregate, 3> kAggregateNames{
    {{Aggregate::kMean, "mean"}, {Aggregate::kWorst, "worst"}, {Aggregate::kCvar, "cvar"}}};
static_assert(control::lists_in_enumerator_order(kAggregateNames), "one name per aggregate, in enumerator order");
constexpr const char* aggregate_name(Aggregate a) { return control::name_of(kAggregateNames, a); }

struct EnsembleSpec {
  Aggregate aggregate = Aggregate::kMean;
  double cvar_alpha = 0.25;  // fraction of the total weight in the tail, (0, 1]

  std::vector<std::string> validate() const;
};

// costs[i] with weight weights[i] > 0. Deterministic: the order of equal costs is the input
// order, so the result never depends on how the costs were computed in parallel.
double aggregate_costs(const EnsembleSpec& spec, std::span<const double> costs, std::span<const double> weights);

}  // namespace ladrc::objectives
