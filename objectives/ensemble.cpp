#include "objectives/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace ladrc::objectives {

std::vector<std::string> EnsembleSpec::validate() const {
  std::vector<std::string> errors;
  if (!(cvar_alpha > 0.0 && cvar_alpha <= 1.0)) {
    std::ostringstream m;
    m << "cvar_alpha: must be in (0, 1], got " << cvar_alpha;
    errors.push_back(m.str());
  }
  return errors;
}

double aggregate_costs(const EnsembleSpec& spec, std::span<const double> costs, std::span<const double> weights) {
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  switch (spec.aggregate) {
    case Aggregate::kMean: {
      double sum = 0.0;
      for (std::size_t i = 0; i < costs.size(); ++i) sum += weights[i] * costs[i];
      return sum / total;
    }
    case Aggregate::kWorst: {
      double worst = -INFINITY;
      for (std::size_t i = 0; i < costs.size(); ++i) worst = std::max(worst, costs[i]);
      return worst;
    }
    case Aggregate::kCvar: {
      std::vector<std::size_t> order(costs.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
      const double tail = spec.cvar_alpha * total;
      double taken = 0.0, sum = 0.0;
      for (std::size_t i : order) {
        const double w = std::min(weights[i], tail - taken);
        if (w <= 0.0) break;
        sum += w * costs[i];
        taken += w;
      }
      return sum / taken;
    }
  }
  return 0.0;
}

}  // namespace ladrc::objectives
