#include "simulation/batched_rollout.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "simulation/closed_loop.hpp"
#include "simulation/divergence_check.hpp"
#include "simulation/lanes.hpp"
#include "simulation/metrics_accumulator.hpp"

// One value per lane is a lanes::Lanes (simulation/lanes.hpp): SIMD registers, element-wise
// IEEE operations, explicit selections. Each formula copies its scalar original's operation
// order (named beside it): floating-point addition is not associative, and the point of this
// file is to give the same bits as the scalar path. A scalar branch on a value becomes both
// sides computed and a select; both sides are finite-or-NaN arithmetic, so computing the side
// the scalar code skips changes nothing.

namespace ladrc::simulation {
namespace {

using lanes::Lanes;
using lanes::Mask;
constexpr int N = lanes::kLanes;
static_assert(N == kRolloutLanes, "one lane per rollout of a group");

inline Lanes one_where(const Mask& m) { return select(m, Lanes::all(1.0), Lanes::all(0.0)); }

// control::sin_cos per lane (its vectorised lane form).
struct SinCosLanes {
  Lanes sin, cos;
};
inline SinCosLanes sin_cos(const Lanes& x) {
  alignas(64) double xs[N], s[N], c[N];
  x.store(xs);
  control::sin_cos_lanes<N>(xs, s, c);
  return {Lanes::load(s), Lanes::load(c)};
}

// One first-order LADRC loop (control/ladrc.hpp, control/eso.hpp, zero-order hold) per lane.
struct Loop1Lanes {
  Lanes ts, b0, l0, l1, kp, inv_b0, u_min, u_max;  // parameters
  Lanes z0, z1, u;                                 // estimate z and u(k-1)

  void set_params(int l, const control::Ladrc<double, 1>& loop) {
    const auto& eso = loop.observer();
    ts.set(l, eso.sample_time());
    b0.set(l, eso.b0());
    l0.set(l, eso.correction_gains()[0]);
    l1.set(l, eso.correction_gains()[1]);
    kp.set(l, loop.kp());
    inv_b0.set(l, loop.inverse_b0());
    u_min.set(l, loop.u_min());
    u_max.set(l, loop.u_max());
  }
  void set_state(int l, const control::EsoState<double, 1>& s) {
    z0.set(l, s.z[0]);
    z1.set(l, s.z[1]);
    u.set(l, s.u_prev);
  }
  void copy_state(int from, int to) {
    z0.set(to, z0[from]);
    z1.set(to, z1[from]);
    u.set(to, u[from]);
  }

  // Ladrc<double, 1>::step: measurement y, reference r -> u(k).
  Lanes step(const Lanes& y, const Lanes& r) {
    const Lanes zb0 = z0 + ts * (z1 + b0 * u);
    const Lanes innovation = y - zb0;
    const Lanes n0 = zb0 + l0 * innovation;
    const Lanes n1 = z1 + l1 * innovation;
    const Lanes u0 = kp * (r - n0);
    const Lanes v = clamp((u0 - n1) * inv_b0, u_min, u_max);
    // Refused at the door (non-finite input) or NaN out: the state stays, u(k-1) repeats.
    const Mask ok = is_finite(y) & is_finite(r) & (v == v);
    z0 = select(ok, n0, z0);
    z1 = select(ok, n1, z1);
    u = select(ok, v, u);
    return u;
  }
};

// One second-order LADRC loop per lane.
struct Loop2Lanes {
  Lanes ts, b0, l0, l1, l2, kp, kd, inv_b0, u_min, u_max;
  Lanes z0, z1, z2, u;

  void set_params(int l, const control::Ladrc<double, 2>& loop) {
    const auto& eso = loop.observer();
    ts.set(l, eso.sample_time());
    b0.set(l, eso.b0());
    l0.set(l, eso.correction_gains()[0]);
    l1.set(l, eso.correction_gains()[1]);
    l2.set(l, eso.correction_gains()[2]);
    kp.set(l, loop.kp());
    kd.set(l, loop.kd());
    inv_b0.set(l, loop.inverse_b0());
    u_min.set(l, loop.u_min());
    u_max.set(l, loop.u_max());
  }
  void set_state(int l, const control::EsoState<double, 2>& s) {
    z0.set(l, s.z[0]);
    z1.set(l, s.z[1]);
    z2.set(l, s.z[2]);
    u.set(l, s.u_prev);
  }
  void copy_state(int from, int to) {
    z0.set(to, z0[from]);
    z1.set(to, z1[from]);
    z2.set(to, z2[from]);
    u.set(to, u[from]);
  }

  // Ladrc<double, 2>::step.
  Lanes step(const Lanes& y, const Lanes& r) {
    const Lanes accel = z2 + b0 * u;
    const Lanes zb0 = z0 + ts * (z1 + 0.5 * ts * accel);
    const Lanes zb1 = z1 + ts * accel;
    const Lanes innovation = y - zb0;
    const Lanes n0 = zb0 + l0 * innovation;
    const Lanes n1 = zb1 + l1 * innovation;
    const Lanes n2 = z2 + l2 * innovation;
    Lanes u0 = kp * (r - n0);
    u0 -= kd * n1;
    const Lanes v = clamp((u0 - n2) * inv_b0, u_min, u_max);
    const Mask ok = is_finite(y) & is_finite(r) & (v == v);
    z0 = select(ok, n0, z0);
    z1 = select(ok, n1, z1);
    z2 = select(ok, n2, z2);
    u = select(ok, v, u);
    return u;
  }
};

using Signals = Lanes[plant::kStateSize];

// control::LadrcCascade<double>::step per lane.
struct CascadeLanes {
  Loop1Lanes x, y, z, vx, vy, vz;
  Loop2Lanes theta, phi, psi;

  void set_params(int l, const control::LadrcCascade<double>& c) {
    using control::Loop;
    x.set_params(l, c.loop1(Loop::kX));
    y.set_params(l, c.loop1(Loop::kY));
    z.set_params(l, c.loop1(Loop::kZ));
    vx.set_params(l, c.loop1(Loop::kVx));
    vy.set_params(l, c.loop1(Loop::kVy));
    vz.set_params(l, c.loop1(Loop::kVz));
    theta.set_params(l, c.loop2(Loop::kTheta));
    phi.set_params(l, c.loop2(Loop::kPhi));
    psi.set_params(l, c.loop2(Loop::kPsi));
  }
  void set_state(int l, const control::LadrcCascade<double>::State& s) {
    using control::Loop;
    using control::loop_index;
    using Cascade = control::LadrcCascade<double>;
    x.set_state(l, s.translation[loop_index(Loop::kX)]);
    y.set_state(l, s.translation[loop_index(Loop::kY)]);
    z.set_state(l, s.translation[loop_index(Loop::kZ)]);
    vx.set_state(l, s.translation[loop_index(Loop::kVx)]);
    vy.set_state(l, s.translation[loop_index(Loop::kVy)]);
    vz.set_state(l, s.translation[loop_index(Loop::kVz)]);
    theta.set_state(l, s.attitude[Cascade::attitude_slot(Loop::kTheta)]);
    phi.set_state(l, s.attitude[Cascade::attitude_slot(Loop::kPhi)]);
    psi.set_state(l, s.attitude[Cascade::attitude_slot(Loop::kPsi)]);
  }
  void copy_state(int from, int to) {
    for (Loop1Lanes* loop : {&x, &y, &z, &vx, &vy, &vz}) loop->copy_state(from, to);
    for (Loop2Lanes* loop : {&theta, &phi, &psi}) loop->copy_state(from, to);
  }

  // ym: measurements; ref: the period's references (the same for all lanes); U: commands.
  void step(const Signals& ym, const ChannelValues& ref, bool attitude_mode, Lanes (&U)[4]) {
    auto r = [&](Channel c) { return Lanes::all(ref[static_cast<int>(c)]); };
    Lanes theta_ref, phi_ref;
    if (attitude_mode) {
      theta_ref = r(Channel::kTheta);
      phi_ref = r(Channel::kPhi);
    } else {
      const Lanes vx_ref = x.step(ym[plant::kX], r(Channel::kX));
      const Lanes vy_ref = y.step(ym[plant::kY], r(Channel::kY));
      const Lanes ux = vx.step(ym[plant::kDx], vx_ref);
      const Lanes uy = vy.step(ym[plant::kDy], vy_ref);
      // control/tilt_to_attitude.hpp through the measured yaw, or the psi observer's estimate
      // when the measurement is not finite.
      const Lanes yaw = select(is_finite(ym[plant::kPsi]), ym[plant::kPsi], psi.z0);
      const SinCosLanes trig = sin_cos(yaw);
      const Lanes& c = trig.cos;
      const Lanes& s = trig.sin;
      theta_ref = ux * c + uy * s;
      phi_ref = ux * s - uy * c;
    }
    const Lanes vz_ref = z.step(ym[plant::kZ], r(Channel::kZ));
    U[0] = vz.step(ym[plant::kDz], vz_ref);
    U[1] = phi.step(ym[plant::kPhi], phi_ref);
    U[2] = theta.step(ym[plant::kTheta], theta_ref);
    U[3] = psi.step(ym[plant::kPsi], r(Channel::kPsi));
  }
};

// control::FaultProcessor<double>::step per lane, with the scalar processor's constants (one
// per scenario: it is built from the nominal model, not from the gains).
struct ProcessorLanes {
  // The six measured signals the estimate differences: phi, dphi, theta, dtheta, dpsi, dz.
  Lanes y_prev[6];
  Lanes realised[4], deficit[4], raw[4];
  Mask primed;
  Mask accepted;  // this period's inputs were finite

  void set_state(int l, const control::FaultProcessorState<double>& s) {
    const control::Measurement<double>& p = s.y_prev;
    const double used_prev[6] = {p.phi, p.dphi, p.theta, p.dtheta, p.dpsi, p.dz};
    for (int i = 0; i < 6; ++i) y_prev[i].set(l, used_prev[i]);
    for (int j = 0; j < 4; ++j) {
      realised[j].set(l, s.realised_prev[j]);
      deficit[j].set(l, s.deficit[j]);
      raw[j].set(l, s.deficit_raw[j]);
    }
    primed.set(l, s.primed);
  }
  void copy_state(int from, int to) {
    for (Lanes& a : y_prev) a.set(to, a[from]);
    for (Lanes& a : realised) a.set(to, a[from]);
    for (Lanes& a : deficit) a.set(to, a[from]);
    for (Lanes& a : raw) a.set(to, a[from]);
    primed.set(to, primed[from]);
  }

  // Up to U_A: estimate the deficit where primed, take the measurement, apply the correction.
  void step(const control::FaultProcessor<double>& fp, const Signals& ym, const Lanes (&U)[4], Lanes (&ua)[4]) {
    using plant::kDphi, plant::kDpsi, plant::kDtheta, plant::kDz, plant::kPhi, plant::kTheta;
    const control::FaultProcessorConfig<double>& c = fp.config();
    const double inv_ts = fp.inverse_sample_time();
    const std::array<double, 3> a = fp.coupling();
    const double lambda = fp.filter_gain();
    const double min_cos = c.min_tilt_cosine;
    const auto& maxc = fp.max_correction();
    accepted = is_finite(U[0]) & is_finite(U[1]) & is_finite(U[2]) & is_finite(U[3]) & is_finite(ym[kPhi]) &
               is_finite(ym[kDphi]) & is_finite(ym[kTheta]) & is_finite(ym[kDtheta]) & is_finite(ym[kDpsi]) &
               is_finite(ym[kDz]);
    const Mask estimate = accepted & primed;
    // FaultProcessor::estimate.
    const Lanes dphi_m = 0.5 * (ym[kDphi] + y_prev[1]);
    const Lanes dtheta_m = 0.5 * (ym[kDtheta] + y_prev[3]);
    const Lanes dpsi_m = 0.5 * (ym[kDpsi] + y_prev[4]);
    const Lanes mean_phi = 0.5 * (ym[kPhi] + y_prev[0]);
    const Lanes mean_theta = 0.5 * (ym[kTheta] + y_prev[2]);
    const Lanes tilt_cos = sin_cos(mean_phi).cos * sin_cos(mean_theta).cos;
    const Mask tilt_ok = tilt_cos >= min_cos;
    const Mask tilt_low = tilt_cos < min_cos;  // not !tilt_ok: both are false for NaN, as there
    Lanes r[4];
    r[0] = select(tilt_ok, c.mass * ((ym[kDz] - y_prev[5]) * inv_ts + c.gravity) / tilt_cos - realised[0], raw[0]);
    r[1] = c.inertia_x * ((ym[kDphi] - y_prev[1]) * inv_ts - a[0] * dtheta_m * dpsi_m) - realised[1];
    r[2] = c.inertia_y * ((ym[kDtheta] - y_prev[3]) * inv_ts - a[1] * dphi_m * dpsi_m) - realised[2];
    r[3] = c.inertia_z * ((ym[kDpsi] - y_prev[4]) * inv_ts - a[2] * dphi_m * dtheta_m) - realised[3];
    for (int j = 0; j < 4; ++j) {
      Lanes next = clamp(deficit[j] + lambda * (r[j] - deficit[j]), -maxc[j], maxc[j]);
      if (j == 0) next = select(tilt_low, deficit[0], next);
      raw[j] = select(estimate, r[j], raw[j]);
      deficit[j] = select(estimate, next, deficit[j]);
    }
    const int used[6] = {kPhi, kDphi, kTheta, kDtheta, kDpsi, kDz};
    for (int i = 0; i < 6; ++i) y_prev[i] = select(accepted, ym[used[i]], y_prev[i]);
    primed = accepted;
    // FaultProcessor::apply, with the deficit as it now stands.
    for (int j = 0; j < 4; ++j) ua[j] = clamp(U[j] - deficit[j], fp.command_lower()[j], fp.command_upper()[j]);
  }

  // FaultProcessor::realised from the clamped rotor squares of U_A (the same inverse mix and
  // clamp the mixer computes; lanes_support checks the geometry is the same), kept where the
  // period's inputs were accepted.
  void record_realised(const control::MixerGeometry<double>& geo, const Lanes (&sq)[4]) {
    const double b = geo.thrust_coeff, bl = geo.thrust_coeff * geo.arm_length, d = geo.torque_coeff;
    realised[0] = select(accepted, b * (sq[0] + sq[1] + sq[2] + sq[3]), realised[0]);
    realised[1] = select(accepted, bl * (sq[0] - sq[1] - sq[2] + sq[3]), realised[1]);
    realised[2] = select(accepted, bl * (-sq[0] - sq[1] + sq[2] + sq[3]), realised[2]);
    realised[3] = select(accepted, d * (-sq[0] + sq[1] - sq[2] + sq[3]), realised[3]);
  }
};

// MetricsAccumulator::add per lane for the tracked channels; the step events (shared times)
// are walked once for all lanes.
struct MetricsLanes {
  struct ChannelLanes {
    Lanes iae, ise, itae, itse, max_abs;
    // StepProgress of the active event, per lane.
    Lanes peak, last_outside, rise_low_t, rise_high_t;
    Mask inside, risen_low, risen_high;
    int next_event = 0;
    int active = -1;

    void start_event() {
      peak = Lanes::all(0.0);
      last_outside = Lanes::all(-1.0);
      rise_low_t = rise_high_t = Lanes::all(0.0);
      inside = risen_low = risen_high = Mask::none();
    }
    StepProgress progress(int l) const {
      StepProgress p;
      p.next_event = next_event;
      p.active = active;
      p.peak_beyond = peak[l];
      p.last_outside = last_outside[l];
      p.inside_now = inside[l] != 0;
      p.risen_low = risen_low[l] != 0;
      p.risen_high = risen_high[l] != 0;
      p.rise_low_time = rise_low_t[l];
      p.rise_high_time = rise_high_t[l];
      return p;
    }
  };
  ChannelLanes ch[kChannelCount];
  Lanes effort, saturated;
  int steps = 0;

  void reset() {
    for (ChannelLanes& c : ch) {
      c.iae = c.ise = c.itae = c.itse = c.max_abs = Lanes::all(0.0);
      c.next_event = 0;
      c.active = -1;
      c.start_event();
    }
    effort = saturated = Lanes::all(0.0);
    steps = 0;
  }
};

struct Workspace {
  plant::StateLanes<N> x;
  Signals y;
  CascadeLanes cascade;
  ProcessorLanes processor;
  MetricsLanes metrics;
  plant::HeldLanes<N> held;
  Lanes U[4], ua[4], squares[4];
  double w[4][N];
  Lanes sat;                       // 1 where a rotor command was clamped this period
  RolloutMetrics lane_metrics[N];  // the closed steps' figures, and the result once finished
  bool live[N];
  bool dead_now[N];
};

class LaneFlight {
 public:
  LaneFlight(const PreparedScenario& p, std::span<const control::LadrcCascade<double>> cascades, Workspace& ws)
      : p_(p), s_(p.scenario), cascades_(cascades), ws_(ws) {}

  void fly(std::span<RolloutMetrics> out) {
    const double ts = p_.nominal.sample_time;
    const int n = static_cast<int>(cascades_.size());
    const bool processed = p_.fault_processor.configured();
    Workspace& w = ws_;
    // Lanes past n fly lane 0's gains and are never reported.
    for (int l = 0; l < N; ++l) {
      for (int i = 0; i < plant::kStateSize; ++i) w.x.v[i][l] = s_.initial_state[i];
      w.live[l] = l < n;
      w.dead_now[l] = false;
      w.cascade.set_params(l, cascades_[static_cast<std::size_t>(l < n ? l : 0)]);
    }
    measure(0);
    for (int l = 0; l < N; ++l) {
      std::array<double, plant::kStateSize> measured;
      for (int i = 0; i < plant::kStateSize; ++i) measured[i] = w.y[i][l];
      const control::Measurement<double> y0 = control::measurement_from_state(measured);
      w.cascade.set_state(l, cascades_[static_cast<std::size_t>(l < n ? l : 0)].initial_state(y0));
      if (processed) {
        const double hover_thrust = p_.nominal.mass * p_.nominal.gravity;
        w.processor.set_state(l, p_.fault_processor.initial_state(y0, {hover_thrust, 0.0, 0.0, 0.0}));
      }
      w.lane_metrics[l] = initial_metrics(s_, p_.events);
    }
    w.metrics.reset();
    int live = n;
    for (int k = 0; k < p_.steps && live > 0; ++k) {
      const double t = k * ts;
      if (k > 0) measure(k);
      const ChannelValues& r = p_.references[static_cast<std::size_t>(k)];
      w.cascade.step(w.y, r, s_.attitude_mode, w.U);
      if (processed) w.processor.step(p_.fault_processor, w.y, w.U, w.ua);
      mix(processed ? w.ua : w.U);
      if (processed) w.processor.record_realised(p_.fault_processor.config().mixer, w.squares);
      const std::array<double, 4> a = s_.faults.effectiveness(t);
      p_.plant.hold_lanes(w.w, plant::RotorVector(a[0], a[1], a[2], a[3]), w.held);
      add_metrics(t, r);
      p_.plant.step_lanes(w.x, t, w.held, s_.disturbances);
      live -= check_divergence_lanes(t + ts, r, out);
    }
    for (int l = 0; l < n; ++l) {
      if (w.live[l]) finish_lane(l, out);
    }
  }

 private:
  void measure(int k) {
    Workspace& w = ws_;
    const double* noise = p_.noise.empty() ? nullptr : p_.noise.at(k);
    for (int i = 0; i < plant::kStateSize; ++i) {
      const Lanes x = Lanes::load(w.x.v[i]);
      w.y[i] = noise ? x + noise[i] : x;
    }
  }

  // fly()'s inverse mixer, clamp and square root (control/mixer_inverse.hpp).
  void mix(const Lanes (&u)[4]) {
    Workspace& w = ws_;
    const control::MixerGeometry<double>& g = p_.mixer;
    const double upper = g.rotor_speed_max * g.rotor_speed_max;
    const Lanes s = u[0] / g.thrust_coeff;
    const Lanes r = u[1] / (g.thrust_coeff * g.arm_length);
    const Lanes p = u[2] / (g.thrust_coeff * g.arm_length);
    const Lanes y = u[3] / g.torque_coeff;
    const Lanes raw[4] = {0.25 * (s + r - p - y), 0.25 * (s - r - p + y), 0.25 * (s - r + p - y),
                          0.25 * (s + r + p + y)};
    Mask saturated = Mask::none();
    for (int i = 0; i < 4; ++i) {
      w.squares[i] = clamp(raw[i], 0.0, upper);
      saturated |= w.squares[i] != raw[i];
      for (int l = 0; l < N; ++l) w.w[i][l] = std::sqrt(w.squares[i][l]);
    }
    w.sat = one_where(saturated);
  }

  // MetricsAccumulator::add on x_k (before the plant step).
  void add_metrics(double t, const ChannelValues& r) {
    Workspace& w = ws_;
    MetricsLanes& m = w.metrics;
    const double dt = p_.nominal.sample_time;
    const MetricOptions& o = s_.metrics;
    for (int c = 0; c < kChannelCount; ++c) {
      if (!w.lane_metrics[0].channels[c].tracked) continue;
      MetricsLanes::ChannelLanes& ch = m.ch[c];
      const Lanes y = Lanes::load(w.x.v[kChannelState[c]]);
      const Lanes e = r[c] - y;
      const Lanes ae = abs(e);
      ch.iae += ae * dt;
      ch.ise += e * e * dt;
      ch.itae += t * ae * dt;
      ch.itse += t * e * e * dt;
      ch.max_abs = max_of(ch.max_abs, ae);
      const std::vector<StepEvent>& events = p_.events[c];
      if (events.empty()) continue;
      while (ch.next_event < static_cast<int>(events.size()) && t + 1e-9 >= events[ch.next_event].time) {
        for (int l = 0; l < N; ++l) {
          if (w.live[l]) close_step(events, ch.progress(l), dt, w.lane_metrics[l].channels[c]);
        }
        ch.start_event();
        ch.active = ch.next_event;
        ++ch.next_event;
      }
      if (ch.active < 0) continue;
      const StepEvent& ev = events[ch.active];
      const double size = std::abs(ev.to - ev.from);
      const double direction = ev.to > ev.from ? 1.0 : -1.0;
      const Lanes progress = (y - ev.from) * direction;
      ch.peak = max_of(ch.peak, (y - ev.to) * direction);
      const Mask low_now = ~ch.risen_low & (progress >= o.rise_low * size);
      ch.risen_low |= low_now;
      ch.rise_low_t = select(low_now, Lanes::all(t), ch.rise_low_t);
      const Mask high_now = ~ch.risen_high & (progress >= o.rise_high * size);
      ch.risen_high |= high_now;
      ch.rise_high_t = select(high_now, Lanes::all(t), ch.rise_high_t);
      ch.inside = abs(y - ev.to) <= o.settling_band * size;
      ch.last_outside = select(ch.inside, ch.last_outside, Lanes::all(t));
    }
    const double hover = p_.hover_rotor_speed;
    Lanes effort = Lanes::all(0.0);
    for (int i = 0; i < 4; ++i) {
      const Lanes relative = (Lanes::load(w.w[i]) - hover) / hover;
      effort += relative * relative;
    }
    m.effort += effort * dt;
    m.saturated += w.sat;
    ++m.steps;
  }

  // check_divergence on every lane; a live lane that diverged is finished with the scalar
  // guard's reason and then shadows a live lane. Returns how many lanes died.
  int check_divergence_lanes(double t_end, const ChannelValues& r, std::span<RolloutMetrics> out) {
    Workspace& w = ws_;
    const DivergenceGuard& g = s_.guard;
    Lanes x[plant::kStateSize];
    for (int i = 0; i < plant::kStateSize; ++i) x[i] = Lanes::load(w.x.v[i]);
    Mask ok = is_finite(x[0]);
    for (int i = 1; i < plant::kStateSize; ++i) ok &= is_finite(x[i]);
    ok &= ~(abs(x[plant::kPhi]) > g.max_tilt) & ~(abs(x[plant::kTheta]) > g.max_tilt);
    ok &= ~(x[plant::kZ] < g.ground_z);
    const Lanes zero = Lanes::all(0.0);
    const Lanes ex = s_.attitude_mode ? zero : x[plant::kX] - r[0];
    const Lanes ey = s_.attitude_mode ? zero : x[plant::kY] - r[1];
    const Lanes ez = x[plant::kZ] - r[2];
    ok &= ~(ex * ex + ey * ey + ez * ez > g.max_position_error * g.max_position_error);
    const Lanes speed2 = x[plant::kDx] * x[plant::kDx] + x[plant::kDy] * x[plant::kDy] + x[plant::kDz] * x[plant::kDz];
    ok &= ~(speed2 > g.max_speed * g.max_speed);
    ok &= ~(abs(x[plant::kDphi]) > g.max_rate) & ~(abs(x[plant::kDtheta]) > g.max_rate) &
          ~(abs(x[plant::kDpsi]) > g.max_rate);
    int died = 0;
    for (int l = 0; l < N; ++l) {
      w.dead_now[l] = !ok[l];
      if (!(w.dead_now[l] && w.live[l])) continue;
      plant::StateVector xs;
      for (int i = 0; i < plant::kStateSize; ++i) xs[i] = x[i][l];
      const double position_ref[3] = {r[0], r[1], r[2]};
      RolloutMetrics& m = w.lane_metrics[l];
      m.diverged = true;
      m.reason = check_divergence(g, xs, position_ref, s_.attitude_mode);
      m.divergence_time = t_end;
      finish_lane(l, out);
      w.live[l] = false;
      ++died;
    }
    bool any_dead_now = false;
    for (int l = 0; l < N; ++l) any_dead_now |= w.dead_now[l];
    if (any_dead_now) shadow_dead_lanes();
    return died;
  }

  // Lanes that have tripped the guard (just now, or padding and shadow lanes tripping with
  // their source) take over a live lane's gains and state.
  void shadow_dead_lanes() {
    Workspace& w = ws_;
    int source = -1;
    for (int l = 0; l < N && source < 0; ++l) {
      if (w.live[l]) source = l;
    }
    if (source < 0) return;  // the flight ends
    for (int l = 0; l < N; ++l) {
      if (!w.dead_now[l]) continue;
      for (int i = 0; i < plant::kStateSize; ++i) w.x.v[i][l] = w.x.v[i][source];
      w.cascade.set_params(l, cascades_[static_cast<std::size_t>(source)]);
      w.cascade.copy_state(source, l);
      w.processor.copy_state(source, l);
    }
  }

  // MetricsAccumulator::finish for lane l into out[l] (the divergence fields already set).
  void finish_lane(int l, std::span<RolloutMetrics> out) {
    Workspace& w = ws_;
    RolloutMetrics& m = w.lane_metrics[l];
    const MetricsLanes& lanes = w.metrics;
    const double ts = p_.nominal.sample_time;
    m.steps = lanes.steps;
    m.effort = lanes.effort[l];
    for (int c = 0; c < kChannelCount; ++c) {
      ChannelMetrics& ch = m.channels[c];
      const MetricsLanes::ChannelLanes& lc = lanes.ch[c];
      if (ch.tracked) {
        ch.iae = lc.iae[l];
        ch.ise = lc.ise[l];
        ch.itae = lc.itae[l];
        ch.itse = lc.itse[l];
        ch.max_abs_error = lc.max_abs[l];
      }
      finish_channel(p_.events[c], lc.progress(l), ts, m.steps, ch);
    }
    finish_totals(static_cast<int>(lanes.saturated[l]), ts, m);
    for (int i = 0; i < plant::kStateSize; ++i) m.final_state[i] = w.x.v[i][l];
    out[static_cast<std::size_t>(l)] = m;
  }

  const PreparedScenario& p_;
  const Scenario& s_;
  std::span<const control::LadrcCascade<double>> cascades_;
  Workspace& ws_;
};

}  // namespace

bool lanes_support(const PreparedScenario& p, const control::LadrcCascade<double>& cascade) {
  if (cascade.config().discretisation != control::EsoDiscretisation::kZeroOrderHold) return false;
  if (!p.fault_processor.configured()) return true;
  const control::MixerGeometry<double>& a = p.fault_processor.config().mixer;
  const control::MixerGeometry<double>& b = p.mixer;
  return a.thrust_coeff == b.thrust_coeff && a.torque_coeff == b.torque_coeff && a.arm_length == b.arm_length &&
         a.rotor_speed_max == b.rotor_speed_max;
}

void fly_lanes(const PreparedScenario& p, std::span<const control::LadrcCascade<double>> cascades,
               std::span<RolloutMetrics> out) {
  if (cascades.empty() || cascades.size() > static_cast<std::size_t>(kRolloutLanes) || out.size() < cascades.size())
    throw std::invalid_argument("fly_lanes: 1 to kRolloutLanes cascades and as many outputs");
  for (const auto& c : cascades) {
    if (!lanes_support(p, c)) throw std::invalid_argument("fly_lanes: cascade or scenario not supported in lanes");
  }
  // About 20 kB: on the stack, so that flying allocates nothing.
  Workspace ws;
  LaneFlight(p, cascades, ws).fly(out);
}

}  // namespace ladrc::simulation
