#include "objectives/loop_margins.hpp"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include "control/ladrc.hpp"

namespace ladrc::objectives {

namespace {

using Complex = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;

// Scalar transfer c (zI - a)^-1 b + d at z (one input column, one output row).
Complex transfer_at(const MatrixXd& a, const MatrixXd& b, const MatrixXd& c, double d, Complex z) {
  const auto n = a.rows();
  if (n == 0) return d;
  const MatrixXcd resolvent = z * MatrixXcd::Identity(n, n) - a.cast<Complex>();
  const Eigen::VectorXcd x = resolvent.partialPivLu().solve(b.cast<Complex>());
  return (c.cast<Complex>() * x)(0, 0) + d;
}

// The joined loop, in one place, so that the open loop, the closed loop and the stability test
// describe the same system: plant states first, then the controller's.
struct JoinedLoop {
  const SampledLoop& loop;

  // L(z) = C_y(z) P(z), u = C_r r - C_y y.
  Complex open_loop(Complex z) const {
    const StateSpace& p = loop.plant;
    const StateSpace& c = loop.controller;
    const Complex plant = transfer_at(p.a, p.b, p.c, p.d(0, 0), z);
    const Complex from_y = transfer_at(c.a, c.b.col(0), c.c, c.d(0, 0), z);
    return -from_y * plant;
  }

  MatrixXd closed_a() const {
    const StateSpace& p = loop.plant;
    const StateSpace& c = loop.controller;
    const auto np = p.a.rows(), nc = c.a.rows();
    MatrixXd a(np + nc, np + nc);
    a.topLeftCorner(np, np) = p.a + p.b * c.d(0, 0) * p.c;
    a.topRightCorner(np, nc) = p.b * c.c;
    a.bottomLeftCorner(nc, np) = c.b.col(0) * p.c;
    a.bottomRightCorner(nc, nc) = c.a;
    return a;
  }

  // y/r of the closed loop.
  Complex closed_loop(Complex z) const {
    const StateSpace& p = loop.plant;
    const StateSpace& c = loop.controller;
    const auto np = p.a.rows(), nc = c.a.rows();
    MatrixXd b(np + nc, 1);
    b.topRows(np) = p.b * c.d(0, 1);
    b.bottomRows(nc) = c.b.col(1);
    MatrixXd out = MatrixXd::Zero(1, np + nc);
    out.leftCols(np) = p.c;
    return transfer_at(closed_a(), b, out, 0.0, z);
  }
};

// The frequency of [lo, hi] (rad/s) at which f changes sign, by bisection on log frequency.
template <class F>
double bisect_sign_change(const F& f, double lo, double hi) {
  const bool lo_negative = f(lo) < 0;
  for (int i = 0; i < 80; ++i) {
    const double mid = std::sqrt(lo * hi);
    if ((f(mid) < 0) == lo_negative) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return std::sqrt(lo * hi);
}

constexpr int kGridPoints = 1500;     // 250 a decade; crossings are then refined by bisection
constexpr double kGridDecades = 6.0;  // below Nyquist

}  // namespace

LoopMargins margins_of(const SampledLoop& loop) {
  LoopMargins m;
  const JoinedLoop joined{loop};
  const double ts = loop.sample_time;
  const Eigen::VectorXcd poles = joined.closed_a().eigenvalues();
  m.stable = true;
  for (const Complex p : poles) m.stable = m.stable && std::abs(p) < 1.0 - 1e-12;
  if (!m.stable) return m;

  const auto z_of = [ts](double w) { return std::polar(1.0, w * ts); };
  const auto open = [&](double w) { return joined.open_loop(z_of(w)); };
  const double nyquist = std::numbers::pi / ts;
  std::vector<double> grid(kGridPoints);
  for (int i = 0; i < kGridPoints; ++i) {
    grid[i] = nyquist * std::pow(10.0, -kGridDecades * (1.0 - double(i) / (kGridPoints - 1)));
  }

  double upper_factor = std::numeric_limits<double>::infinity();  // smallest k > 1
  double lower_factor = 0.0;                                      // largest k < 1
  const auto phase_crossing = [&](Complex l) {
    if (!(l.real() < 0)) return;
    const double k = 1.0 / std::abs(l);
    if (k > 1.0) upper_factor = std::min(upper_factor, k);
    if (k < 1.0) lower_factor = std::max(lower_factor, k);
  };
  const auto magnitude_minus_one = [&](double w) { return std::abs(open(w)) - 1.0; };
  const auto imaginary = [&](double w) { return open(w).imag(); };
  for (int i = 0; i + 1 < kGridPoints; ++i) {
    const double lo = grid[i], hi = grid[i + 1];
    const Complex l_lo = open(lo), l_hi = open(hi);
    if ((std::abs(l_lo) < 1.0) != (std::abs(l_hi) < 1.0)) {
      const double wc = bisect_sign_change(magnitude_minus_one, lo, hi);
      double pm = std::arg(open(wc)) + std::numbers::pi;  // in [0, 2 pi)
      if (pm > std::numbers::pi) pm -= 2 * std::numbers::pi;
      const double pm_deg = pm * 180.0 / std::numbers::pi;
      if (!m.phase_margin_deg || pm_deg < *m.phase_margin_deg) {
        m.phase_margin_deg = pm_deg;
        m.crossover_rad_s = wc;
        m.delay_margin_s = pm / wc;
      }
    }
    if ((l_lo.imag() < 0) != (l_hi.imag() < 0)) phase_crossing(open(bisect_sign_change(imaginary, lo, hi)));
  }
  phase_crossing(open(nyquist));  // z = -1: L is real there
  if (std::isfinite(upper_factor)) m.gain_margin_upper_db = 20.0 * std::log10(upper_factor);
  if (lower_factor > 0.0) m.gain_margin_lower_db = 20.0 * std::log10(lower_factor);

  const double dc = std::abs(joined.closed_loop(Complex(1.0, 0.0)));
  const auto below_half_power = [&](double w) { return std::abs(joined.closed_loop(z_of(w))) - dc / std::sqrt(2.0); };
  for (int i = 0; i + 1 < kGridPoints; ++i) {
    if (below_half_power(grid[i]) >= 0 && below_half_power(grid[i + 1]) < 0) {
      m.bandwidth_rad_s = bisect_sign_change(below_half_power, grid[i], grid[i + 1]);
      break;
    }
  }
  return m;
}

namespace {

// The runtime's loop as the linear map its step() is with the clamps open: state
// (z_0 .. z_n, y_prev, u_prev), inputs (y, r), output u, read off one unit input at a time.
template <int Order>
std::optional<StateSpace> identified_ladrc(const LadrcLoopUnderTest& spec) {
  control::Ladrc<double, Order> law;
  const double inf = std::numeric_limits<double>::infinity();
  if (!law.configure(spec.gains, spec.sample_time, -inf, inf, spec.discretisation)) return std::nullopt;
  using State = typename control::Ladrc<double, Order>::State;
  static constexpr int kStates = Order + 3;
  const auto to_vector = [](const State& s) {
    Eigen::VectorXd v(kStates);
    for (int i = 0; i <= Order; ++i) v(i) = s.z[i];
    v(Order + 1) = s.y_prev;
    v(Order + 2) = s.u_prev;
    return v;
  };
  const auto from_vector = [](const Eigen::VectorXd& v) {
    State s{};
    for (int i = 0; i <= Order; ++i) s.z[i] = v(i);
    s.y_prev = v(Order + 1);
    s.u_prev = v(Order + 2);
    return s;
  };
  StateSpace c{MatrixXd(kStates, kStates), MatrixXd(kStates, 2), MatrixXd(1, kStates), MatrixXd(1, 2)};
  for (int j = 0; j < kStates; ++j) {
    State s = from_vector(Eigen::VectorXd::Unit(kStates, j));
    c.c(0, j) = law.step(s, 0.0, 0.0);
    c.a.col(j) = to_vector(s);
  }
  for (int input = 0; input < 2; ++input) {
    State s{};
    c.d(0, input) = law.step(s, input == 0 ? 1.0 : 0.0, input == 1 ? 1.0 : 0.0);
    c.b.col(input) = to_vector(s);
  }
  return c;
}

// y^(n) = b u, zero-order hold over Ts, u applied `delay` periods late: states
// (y, [dy], u(k-1), .., u(k-delay)).
StateSpace sampled_plant(int order, double b, double ts, int delay) {
  const int n = order + delay;
  StateSpace p{MatrixXd::Zero(n, n), MatrixXd::Zero(n, 1), MatrixXd::Zero(1, n), MatrixXd::Zero(1, 1)};
  Eigen::VectorXd gamma(order);
  if (order == 1) {
    p.a(0, 0) = 1.0;
    gamma << b * ts;
  } else {
    p.a.topLeftCorner(2, 2) << 1.0, ts, 0.0, 1.0;
    gamma << b * ts * ts / 2.0, b * ts;
  }
  if (delay == 0) {
    p.b.topRows(order) = gamma;
  } else {
    p.a.block(0, n - 1, order, 1) = gamma;  // the oldest held input drives the plant
    p.b(order, 0) = 1.0;
    for (int i = order + 1; i < n; ++i) p.a(i, i - 1) = 1.0;
  }
  p.c(0, 0) = 1.0;
  return p;
}

}  // namespace

std::array<LoopMargins, control::kLoopCount> cascade_margins(const plant::QuadrotorParams& nominal,
                                                             const LadrcGainSet& gains,
                                                             control::EsoDiscretisation discretisation) {
  std::array<LoopMargins, control::kLoopCount> margins{};
  for (const control::Loop l : control::kAllLoops) {
    margins[control::loop_index(l)] = tuned_loop_margins(nominal, gains, discretisation, l);
  }
  return margins;
}

LoopMargins tuned_loop_margins(const plant::QuadrotorParams& nominal, const LadrcGainSet& gains,
                               control::EsoDiscretisation discretisation, control::Loop loop) {
  const int i = control::loop_index(loop);
  // The loop acts on measurements measurement_delay periods old (docs/model.md, "Motors and
  // delay"): in a SISO loop that delay multiplies L as one at the plant input does.
  const std::optional<SampledLoop> sampled =
      sampled_ladrc_loop({control::loop_order(loop), nominal_b0(nominal)[i], gains[i], nominal.sample_time,
                          discretisation, nominal.measurement_delay});
  return sampled ? margins_of(*sampled) : LoopMargins{};
}

std::optional<SampledLoop> sampled_ladrc_loop(const LadrcLoopUnderTest& spec) {
  if (spec.delay < 0 || !(std::isfinite(spec.plant_gain) && spec.plant_gain > 0)) return std::nullopt;
  std::optional<StateSpace> controller;
  if (spec.order == 1) controller = identified_ladrc<1>(spec);
  if (spec.order == 2) controller = identified_ladrc<2>(spec);
  if (!controller) return std::nullopt;
  return SampledLoop{sampled_plant(spec.order, spec.plant_gain, spec.sample_time, spec.delay), *controller,
                     spec.sample_time};
}

}  // namespace ladrc::objectives
