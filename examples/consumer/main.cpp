// Flies the hover scenario (from rest at the origin to (2, -2, 1) m, yaw 0, like
// configs/scenarios/paper_hover_noise.json without its noise) with tuned gains from a
// generated gains.hpp and the installed ladrc::control runtime, on a plant written here: the 12-state
// model of docs/model.md flying the airframe the header records (kAirframe), rotor commands
// held over each period, one RK4 step per period. When the header's airframe has them, the
// plant adds what a real aircraft has (docs/model.md, "Motors and delay"): first-order rotors
// (motor_time_constant > 0; their speeds are then part of the integrated state, slewing at
// most rotor_accel_max when that is > 0), an idle speed (rotor_speed_min, the lower clamp of
// every command) and measurement_delay whole periods between the sensors and the controller.
// Prints the final position error.
//
//   hover [--duration S] [--ts S] [--rotor-fault ALPHA] [--fault-processor]
//     --ts S             run the controller and the plant at S seconds per period instead of
//                        the tuned kSampleTime; the observers are rebuilt at S (the delay stays
//                        measurement_delay periods)
//     --rotor-fault A    from t = 5 s rotor 1 delivers A of its thrust (0.8 = 20 % loss)
//     --fault-processor  put the runtime's fault processor between cascade and mixer
//
// Exit status: 0 when the flight stayed finite, 1 when the runtime refused the gains, 2 on
// bad arguments. Judging the error is the caller's job (scripts/consumer_check.sh).
//
// It needs a gains.hpp from ladrc-tune 0.1.0 after issue 18, whose Airframe ends in
// rotor_speed_min, rotor_inertia, motor_time_constant, rotor_accel_max and measurement_delay:
// an older header has no rotor inertia to fly and is refused at compile time (regenerate it
// with `ladrc-tune tune`).

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include <ladrc/control/fault_processor.hpp>
#include <ladrc/control/ladrc_cascade.hpp>
#include <ladrc/control/mixer.hpp>
#include <ladrc/control/tuned_cascade.hpp>
#include "gains.hpp"

#ifndef LADRC_CONSUMER_SCALAR
#define LADRC_CONSUMER_SCALAR float
#endif
// The job's header_namespace: CMakeLists.txt passes its cache variable LADRC_GAINS_NAMESPACE.
#ifndef LADRC_GAINS_NAMESPACE
#error "define LADRC_GAINS_NAMESPACE as the namespace of gains.hpp (cmake -DLADRC_GAINS_NAMESPACE=<header_namespace>)"
#endif

namespace {

using Scalar = LADRC_CONSUMER_SCALAR;  // the controller's arithmetic; the plant stays double
namespace tuned = LADRC_GAINS_NAMESPACE;
namespace ctl = ladrc::control;

template <class A, class = void>
struct HasRealAirframe : std::false_type {};
template <class A>
struct HasRealAirframe<
    A, std::void_t<decltype(A::rotor_speed_min), decltype(A::rotor_inertia), decltype(A::motor_time_constant),
                   decltype(A::rotor_accel_max), decltype(A::measurement_delay)>> : std::true_type {};
static_assert(HasRealAirframe<std::remove_cv_t<decltype(tuned::kAirframe)>>::value,
              "gains.hpp predates issue 18 (its Airframe lacks rotor_speed_min, rotor_inertia, motor_time_constant, "
              "rotor_accel_max, measurement_delay): regenerate it with `ladrc-tune tune`");

// X = (phi, dphi, theta, dtheta, psi, dpsi, x, dx, y, dy, z, dz), world z up, then the four
// rotor speeds [rad/s] when the motors lag (unused otherwise).
constexpr int kRigidStates = 12;
using State = std::array<double, kRigidStates + 4>;
using Rotors = std::array<double, 4>;

// The most periods of delay flown here (the project's plant::kMaxMeasurementDelay).
constexpr int kMaxDelay = 16;

// The true aircraft: the header's airframe, as a consumer's own simulator would take it from
// the file the gains were tuned with.
struct Plant {
  double m = tuned::kAirframe.mass, g = tuned::kAirframe.gravity, l = tuned::kAirframe.arm_length;
  double b = tuned::kAirframe.thrust_coeff, d = tuned::kAirframe.torque_coeff;
  double jx = tuned::kAirframe.inertia_x, jy = tuned::kAirframe.inertia_y, jz = tuned::kAirframe.inertia_z;
  double jrz = tuned::kAirframe.rotor_inertia;
  double w_min = tuned::kAirframe.rotor_speed_min, w_max = tuned::kAirframe.rotor_speed_max;
  double tau = tuned::kAirframe.motor_time_constant;                 // [s], 0: rotors follow at once
  double accel_max = tuned::kAirframe.rotor_accel_max;               // [rad/s^2], 0: no slew limit
  int delay = static_cast<int>(tuned::kAirframe.measurement_delay);  // periods

  bool lag() const { return tau > 0.0; }
  double hover_speed() const { return std::sqrt(m * g / (4.0 * b)); }

  // dX/dt for rotor commands w [rad/s] and effectiveness alpha, docs/model.md's equations; with
  // lag the thrust comes from the rotor speeds in X, which approach w at rate 1/tau.
  State derivative(const State& x, const Rotors& w, const Rotors& alpha) const {
    Rotors speed = w;
    if (lag()) {
      for (int i = 0; i < 4; ++i) speed[i] = x[kRigidStates + i];
    }
    Rotors s;
    for (int i = 0; i < 4; ++i) s[i] = alpha[i] * speed[i] * speed[i];
    const double u1 = b * (s[0] + s[1] + s[2] + s[3]);
    const double u2 = b * l * (s[0] - s[1] - s[2] + s[3]);
    const double u3 = b * l * (-s[0] - s[1] + s[2] + s[3]);
    const double u4 = d * (-s[0] + s[1] - s[2] + s[3]);
    const double omega_r = speed[0] - speed[1] + speed[2] - speed[3];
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
    if (lag()) {
      for (int i = 0; i < 4; ++i) {
        double rate = (w[i] - speed[i]) / tau;
        if (accel_max > 0.0) rate = std::fmax(-accel_max, std::fmin(accel_max, rate));
        dx[kRigidStates + i] = rate;
      }
    }
    return dx;
  }

  // Classic RK4 over one period with the commands w and alpha held (zero-order hold).
  void step(State& x, const Rotors& w, const Rotors& alpha, double ts) const {
    const auto add = [](const State& a, const State& k, double h) {
      State r;
      for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] + h * k[i];
      return r;
    };
    const State k1 = derivative(x, w, alpha);
    const State k2 = derivative(add(x, k1, ts / 2), w, alpha);
    const State k3 = derivative(add(x, k2, ts / 2), w, alpha);
    const State k4 = derivative(add(x, k3, ts), w, alpha);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += ts / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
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
  if (plant.delay < 0 || plant.delay > kMaxDelay) {
    std::fprintf(stderr, "gains.hpp: measurement_delay %d is outside [0, %d] periods\n", plant.delay, kMaxDelay);
    return 1;
  }
  State x{};  // at rest on the origin, level; lagging rotors already at hover speed
  if (plant.lag()) {
    const double spin = std::fmax(plant.w_min, std::fmin(plant.w_max, plant.hover_speed()));
    for (int i = 0; i < 4; ++i) x[kRigidStates + i] = spin;
  }
  const auto measure = [&] {
    std::array<Scalar, 12> state{};
    for (int i = 0; i < 12; ++i) state[i] = static_cast<Scalar>(x[i]);
    return ctl::measurement_from_state(state);
  };
  // The last delay + 1 measurements, oldest first seen by the controller: it acts on y[k - d].
  std::array<ctl::Measurement<Scalar>, kMaxDelay + 1> history{};
  history.fill(measure());
  ctl::Measurement<Scalar> y = history[0];
  auto state = cascade.initial_state(y);
  const Scalar hover = cascade.config().hover_thrust;
  ctl::FaultProcessorState<Scalar> processor_state{};
  if (opt.fault_processor) processor_state = processor.initial_state(y, {hover, Scalar(0), Scalar(0), Scalar(0)});

  ctl::Setpoint<Scalar> r;
  r.x = Scalar(2);
  r.y = Scalar(-2);
  r.z = Scalar(1);
  const long steps = std::lround(opt.duration / opt.ts);
  const std::size_t slots = static_cast<std::size_t>(plant.delay) + 1;
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * opt.ts;
    history[static_cast<std::size_t>(k) % slots] = measure();
    y = history[static_cast<std::size_t>(k + 1) % slots];  // d periods old (the current one when d = 0)
    const ctl::CascadeCommand<Scalar> command = cascade.step(state, y, r);
    const std::array<Scalar, 4> u = opt.fault_processor ? processor.step(processor_state, y, command.U) : command.U;
    const std::array<Scalar, 4> squares = ctl::clamp_rotor_squares(mixer, ctl::inverse_mix(mixer, u));
    Rotors w, alpha{1.0, 1.0, 1.0, 1.0};
    for (int i = 0; i < 4; ++i) w[i] = std::fmax(plant.w_min, std::sqrt(static_cast<double>(squares[i])));
    if (t >= 5.0) alpha[0] = opt.fault_alpha;
    plant.step(x, w, alpha, opt.ts);
  }

  const double ex = 2.0 - x[6], ey = -2.0 - x[8], ez = 1.0 - x[10];
  const double error = std::sqrt(ex * ex + ey * ey + ez * ez);
  std::printf("controller scalar: %s, Ts = %g s (tuned at %g s), %g s flown%s%s\n",
              sizeof(Scalar) == sizeof(float) ? "float" : "double", opt.ts, tuned::kSampleTime, opt.duration,
              opt.fault_alpha < 1.0 ? ", rotor 1 fault from 5 s" : "",
              opt.fault_processor ? ", fault processor on" : "");
  std::printf(
      "airframe from gains.hpp: m = %g kg, Jx = %g kg m^2, w in [%g, %g] rad/s, motor lag %g s, delay %d "
      "periods\n",
      plant.m, plant.jx, plant.w_min, plant.w_max, plant.tau, plant.delay);
  std::printf("final position: x %.6f, y %.6f, z %.6f m\n", x[6], x[8], x[10]);
  std::printf("final position error: %.6g m\n", error);
  return std::isfinite(error) ? 0 : 1;
}
