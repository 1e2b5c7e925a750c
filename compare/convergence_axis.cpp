#include "compare/convergence_axis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ladrc::compare {

std::string convergence_y_axis(const std::vector<std::vector<double>>& curves) {
  double low = INFINITY, high = -INFINITY;
  std::vector<double> finals;
  for (const auto& curve : curves) {
    double last = NAN;
    for (double v : curve) {
      if (!std::isfinite(v)) continue;
      low = std::min(low, v);
      high = std::max(high, v);
      last = v;
    }
    if (std::isfinite(last)) finals.push_back(last);
  }
  if (!std::isfinite(low) || low <= 0.0) return "";
  std::sort(finals.begin(), finals.end());
  const double typical_final = finals.empty() ? high : finals[finals.size() / 2];
  char range[160];
  if (high > 10.0 * low && typical_final < 2.0 * low) {
    // Most methods end within a few per cent of each other (a tuning stage): a linear axis
    // over the span of the typical final costs shows their ranking; the first, steep
    // iterations and the stragglers leave the top of the plot.
    const double top = low + 8.0 * (typical_final - low) + 1e-9 * low;
    std::snprintf(range, sizeof range, "set yrange [%.6g:%.6g]\n", low - 0.05 * (top - low), top);
  } else if (high > 10.0 * low) {
    std::snprintf(range, sizeof range, "set logscale y\nset yrange [%.6g:%.6g]\n", 0.95 * low, 10.0 * low);
  } else {
    const double pad = 0.05 * (high - low) + 1e-12 * low;
    std::snprintf(range, sizeof range, "set yrange [%.6g:%.6g]\n", low - pad, high + pad);
  }
  return range;
}

}  // namespace ladrc::compare
