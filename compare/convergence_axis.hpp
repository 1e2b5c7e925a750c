#pragma once
// The y axis of `compare`'s convergence plot (median best cost against evaluations).

#include <string>
#include <vector>

namespace ladrc::compare {

// gnuplot commands for the y axis of these curves (NaN = no point yet), "" when gnuplot's
// own choice is best (a cost <= 0). Rules: curves within 10x of their lowest cost get a
// linear axis over their span; wider spans whose median final cost is within 2x of the
// lowest (a tuning stage: every method ends close, the first candidates cost far more) get
// a linear axis from the lowest cost to 8x the median final's distance above it, so that the
// ranking at the end is readable; other wide spans (test functions converging by decades) a
// logarithmic axis over one decade above the lowest cost.
std::string convergence_y_axis(const std::vector<std::vector<double>>& curves);

}  // namespace ladrc::compare
