// Flies the hover scenario (from rest at the origin to (2, -2, 1) m, yaw 0, like
// configs/scenarios/paper_hover_noise.json without its noise) with tuned gains from a
// generated gains.hpp and the installed ladrc::control runtime, on a plant written here: the 12-state
// model of docs/model.md, rotor speeds held over each period, one RK4 step per period.
// Prints the final position error.
//
//   hover [--duration S] [--ts S] [--rotor-fault ALPHA] [--fault-processor]
//     --ts S             run the controller and the plant at S seconds per period instead of
//                        the tuned kSampleTime; the observers are rebuilt at S
//     --rotor-fault A    from t = 5 s rotor 1 delivers A of its thrust (0.8 = 20 % loss)
//     --fault-processor  put the runtime's fault processor between cascade and mixer
//
// Exit status: 0 when the flight stayed finite, 1 when the runtime refused the gains, 2 on
// bad arguments. Judging the error is the caller's job (scripts/consumer_check.sh).

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <ladrc/control/fault_processor.hpp>
#include <ladrc/control/ladrc_cascade.hpp>
#include <ladrc/control/mixer_inverse.hpp>
#include <ladrc/control/tuned_cascade.hpp>
#include "gains.hpp"

#ifndef LADRC_CONSUMER_SCALAR
#define LADRC_CONSUMER_SCALAR float
#endif
#ifndef LADRC_GAINS_NAMESPACE
#define LADRC_GAINS_NAMESPACE tuned_gains  // the job's header_namespace
#endif

namespace {

using Scalar = LADRC_CONSUMER_SCALAR;  // the controller's arithmetic; the plant stays double
namespace tuned = LADRC_GAINS_NAMESPACE;
namespace ctl = ladrc::control;

// State X = (phi, dphi, theta, dtheta, psi, dpsi, x, dx, y, dy, z, dz), world z up.
using State = std::array<double, 12>;
using Rotors = std::array<double, 4>;

// The true aircraft: Table 1 of the paper, written out here rather than read from the
// header, as a consumer's own simulator would have it.
struct Plant {
  double m = 1.731, g = 9.7913, l = 0.225, b = 1.0792e-5, d = 1.8992e-7;
  double jx = 9.5065e-3, jy = 1.0e-2, jz = 1.6580e-2, jrz = 6.0e-5;

  // dX/dt for rotor speeds w [rad/s] and effectiveness alpha, docs/model.md's equations.
  State derivative(const State& x, const Rotors& w, const Rotors& alpha) const {
    Rotors s;
    for (int i = 0; i < 4; ++i) s[i] = alpha[i] * w[i] * w[i];
    const double u1 = b * (s[0] + s[1] + s[2] + s[3]);
    const double u2 = b * l * (s[0] - s[1] - s[2] + s[3]);
    const double u3 = b * l * (-s[0] - s[1] + s[2] + s[3]);
    const double u4 = d * (-s[0] + s[1] - s[2] + s[3]);
    const double omega_r = w[0] - w[1] + w[2] - w[3];
    const double phi = x[0], dphi = x[1], theta = x[2], dtheta = x[3], psi = x[4], dpsi = x[5];
    State dx{};
    dx[0] = dphi;
    dx[1] = (jy - jz) / jx * dtheta * dpsi + jrz / jx * omega_r * dtheta + u2 / jx;
    dx[2] = dtheta;
    dx[3] = (jz - jx) / jy * dphi * dpsi - jrz / jy * omega_r * dphi + u3 / jy;
    dx[4] = dpsi;
    dx[5] = (jx - jy) / jz * dphi * dtheta + u4 / jz;
    dx[6] = x[7];
    dx[7] = (std::cos(phi) * std::sin(theta) * std::cos(psi) + std::sin(phi) * std::sin(psi)) * u1 / m;
    dx[8] = x[9];
    dx[9] = (std::cos(phi) * std::sin(theta) * std::sin(psi) - std::sin(phi) * std::cos(psi)) * u1 / m;
    dx[10] = x[11];
    dx[11] = std::cos(phi) * std::cos(theta) * u1 / m - g;
    return dx;
  }

  // Classic RK4 over one period with w and alpha held (zero-order hold).
  void step(State& x, const Rotors& w, const Rotors& alpha, double ts) const {
    const auto add = [](const State& a, const State& k, double h) {
      State r;
      for (int i = 0; i < 12; ++i) r[i] = a[i] + h * k[i];
      return r;
    };
    const State k1 = derivative(x, w, alpha);
    const State k2 = derivative(add(x, k1, ts / 2), w, alpha);
    const State k3 = derivative(add(x, k2, ts / 2), w, alpha);
    const State k4 = derivative(add(x, k3, ts), w, alpha);
    for (int i = 0; i < 12; ++i) x[i] += ts / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
};

struct Options {
  double duration = 20.0;
  double ts = tuned::kSampleTime;
  double fault_alpha = 1.0;
  bool fault_processor = false;
};

bool parse_number(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(out) && out > 0.0;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (std::strcmp(argv[i], "--fault-processor") == 0) {
      o.fault_processor = true;
    } else if (std::strcmp(argv[i], "--duration") == 0 && has_value) {
      if (!parse_number(argv[++i], o.duration)) return false;
    } else if (std::strcmp(argv[i], "--ts") == 0 && has_value) {
      if (!parse_number(argv[++i], o.ts)) return false;
    } else if (std::strcmp(argv[i], "--rotor-fault") == 0 && has_value) {
      if (!parse_number(argv[++i], o.fault_alpha) || o.fault_alpha > 1.0) return false;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt)) {
    std::fprintf(stderr, "usage: hover [--duration S] [--ts S] [--rotor-fault ALPHA] [--fault-processor]\n");
    return 2;
  }
  const Scalar ts = static_cast<Scalar>(opt.ts);

  // The one-line integration: the header's kTuned configures the whole cascade.
  ctl::LadrcCascade<Scalar> cascade;
  if (!ctl::configure_tuned(cascade, tuned::kTuned, ts)) {
    std::fprintf(stderr, "the runtime refused the gains in gains.hpp\n");
    return 1;
  }
  const ctl::MixerGeometry<Scalar> mixer = ctl::tuned_mixer<Scalar>(tuned::kTuned);
  ctl::FaultProcessor<Scalar> processor;
  if (opt.fault_processor) {
    const auto config = ctl::tuned_fault_processor_config<Scalar>(tuned::kTuned, ts);
    if (!config || !processor.configure(*config)) {
      std::fprintf(stderr, "the runtime refused the fault processor configuration\n");
      return 1;
    }
  }

  const Plant plant;
  State x{};  // at rest on the origin, level
  ctl::Measurement<Scalar> y{};
  const auto measure = [&] {
    std::array<Scalar, 12> state{};
    for (int i = 0; i < 12; ++i) state[i] = static_cast<Scalar>(x[i]);
    y = ctl::measurement_from_state(state);
  };
  measure();
  auto state = cascade.initial_state(y);
  const Scalar hover = cascade.config().hover_thrust;
  ctl::FaultProcessorState<Scalar> processor_state{};
  if (opt.fault_processor) processor_state = processor.initial_state(y, {hover, Scalar(0), Scalar(0), Scalar(0)});

  ctl::Setpoint<Scalar> r;
  r.x = Scalar(2);
  r.y = Scalar(-2);
  r.z = Scalar(1);
  const long steps = std::lround(opt.duration / opt.ts);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * opt.ts;
    measure();
    const ctl::CascadeCommand<Scalar> command = cascade.step(state, y, r);
    const std::array<Scalar, 4> u = opt.fault_processor ? processor.step(processor_state, y, command.U) : command.U;
    const std::array<Scalar, 4> squares = ctl::clamp_rotor_squares(mixer, ctl::inverse_mix(mixer, u));
    Rotors w, alpha{1.0, 1.0, 1.0, 1.0};
    for (int i = 0; i < 4; ++i) w[i] = std::sqrt(static_cast<double>(squares[i]));
    if (t >= 5.0) alpha[0] = opt.fault_alpha;
    plant.step(x, w, alpha, opt.ts);
  }

  const double ex = 2.0 - x[6], ey = -2.0 - x[8], ez = 1.0 - x[10];
  const double error = std::sqrt(ex * ex + ey * ey + ez * ez);
  std::printf("controller scalar: %s, Ts = %g s (tuned at %g s), %g s flown%s%s\n",
              sizeof(Scalar) == sizeof(float) ? "float" : "double", opt.ts, tuned::kSampleTime, opt.duration,
              opt.fault_alpha < 1.0 ? ", rotor 1 fault from 5 s" : "",
              opt.fault_processor ? ", fault processor on" : "");
  std::printf("final position: x %.6f, y %.6f, z %.6f m\n", x[6], x[8], x[10]);
  std::printf("final position error: %.6g m\n", error);
  return std::isfinite(error) ? 0 : 1;
}
