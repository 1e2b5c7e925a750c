#include "report/report_total_disturbance.hpp"

#include <algorithm>
#include <cmath>

namespace ladrc::report {

std::vector<double> true_total_disturbance(const std::vector<double>& rate, const std::vector<double>& command,
                                           double b0, double ts) {
  const std::size_t n = std::min(rate.size(), command.size());
  std::vector<double> f(n, std::nan(""));
  for (std::size_t k = 0; k + 1 < n; ++k) f[k] = (rate[k + 1] - rate[k]) / ts - b0 * command[k];
  return f;
}

std::vector<double> observer_view(const std::vector<double>& f, double w0, double ts) {
  // Three first-order lags with the observer's z-plane pole beta = exp(-w0 Ts) (DESIGN.md:
  // ZOH ESO poles at beta), unit DC gain, fed with the previous period's value.
  const double beta = std::exp(-w0 * ts);
  std::vector<double> out(f.size(), std::nan(""));
  double s1 = 0.0, s2 = 0.0, s3 = 0.0;
  bool primed = false;
  double last = 0.0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double in = k == 0 ? f[0] : f[k - 1];
    if (std::isfinite(in)) last = in;
    if (!primed) {
      if (!std::isfinite(in)) continue;
      s1 = s2 = s3 = in;
      primed = true;
    }
    s1 = beta * s1 + (1.0 - beta) * last;
    s2 = beta * s2 + (1.0 - beta) * s1;
    s3 = beta * s3 + (1.0 - beta) * s2;
    out[k] = s3;
  }
  return out;
}

}  // namespace ladrc::report
