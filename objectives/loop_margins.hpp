#pragma once
// Stability margins of one tuned loop, as a flight-test engineer checks them before flying a
// gain set: the loop linearised about hover on its nominal plant, sampled as it runs.
//
// The loop (docs/model.md, "Loop margins"): the plant y^(n) = b u of the loop's order n with
// the airframe's nominal b (1 for x, y, z; g for vx, vy; 1/m for vz; 1/Jy, 1/Jx, 1/Jz for
// theta, phi, psi), its input held over each period (zero-order hold) and applied `delay`
// whole periods late; the controller is the runtime's own discrete LADRC loop
// (control/ladrc.hpp: the discrete ESO and the law, clamps open), identified from its step()
// as the linear map it is, so that the margins describe the code that flies. Inner loops count
// as ideal for the outer ones (the cascade's bandwidth separation).
//
// Broken at the plant input, the open loop is L(z) = C_y(z) P(z), with u = C_r(z) r - C_y(z) y.
//   gain margin    the factor k on L at which the closed loop loses stability: the nearest
//                  crossing of the negative real axis above 1 (upper) and below 1 (lower: an
//                  observer's integral action on a double integrator is conditionally
//                  stable, so too little gain destabilises it too)
//   phase margin   180 deg + arg L at the gain crossover |L| = 1 (the smallest if several)
//   delay margin   phase margin / crossover frequency: the extra delay the loop tolerates
//   bandwidth      the lowest frequency at which the closed loop y/r falls 3 dB below its
//                  gain at zero frequency
// Frequencies run up to the Nyquist frequency pi / Ts. An unstable closed loop has no margins.

#include <Eigen/Dense>
#include <array>
#include <optional>

#include "control/ladrc_gains.hpp"
#include "control/loops.hpp"
#include "objectives/controller_setup.hpp"
#include "plant/quadrotor_params.hpp"

namespace ladrc::objectives {

struct LoopMargins {
  bool stable = false;  // every closed-loop pole strictly inside the unit circle
  // nullopt where L never reaches that crossing below Nyquist (the margin is infinite).
  std::optional<double> gain_margin_upper_db;  // > 0 dB
  std::optional<double> gain_margin_lower_db;  // < 0 dB
  std::optional<double> phase_margin_deg;
  std::optional<double> crossover_rad_s;  // where |L| = 1, for the phase margin given
  std::optional<double> delay_margin_s;
  std::optional<double> bandwidth_rad_s;  // nullopt: within 3 dB up to Nyquist
};

// x(k+1) = a x(k) + b u(k), y(k) = c x(k) + d u(k).
struct StateSpace {
  Eigen::MatrixXd a, b, c, d;
};

// A sampled loop: the plant maps u to the measured y (one output); the controller maps
// (y, r), in that order, to u.
struct SampledLoop {
  StateSpace plant;
  StateSpace controller;
  double sample_time = 0.01;  // Ts [s]
};

LoopMargins margins_of(const SampledLoop& loop);

struct LadrcLoopUnderTest {
  int order = 1;                      // plant order n: 1 or 2
  double plant_gain = 1.0;            // b of y^(n) = b u, the airframe's nominal value
  control::LadrcGains<double> gains;  // the tuned b0, w0, wc
  double sample_time = 0.01;          // Ts [s]
  control::EsoDiscretisation discretisation = control::EsoDiscretisation::kZeroOrderHold;
  int delay = 0;  // whole periods between u(k) and the plant applying it
};

// nullopt when the runtime refuses the gains (non-finite or <= 0) or order is not 1 or 2.
std::optional<SampledLoop> sampled_ladrc_loop(const LadrcLoopUnderTest& loop);

// Loop `loop` of a gain set on the nominal airframe (the plant gain of objectives::nominal_b0,
// the airframe's sample time, its measurement_delay as the delay; motor lag is not modelled);
// a loop the runtime refuses is reported unstable.
LoopMargins tuned_loop_margins(const plant::QuadrotorParams& nominal, const LadrcGainSet& gains,
                               control::EsoDiscretisation discretisation, control::Loop loop);

// tuned_loop_margins of every loop, in control::Loop order.
std::array<LoopMargins, control::kLoopCount> cascade_margins(const plant::QuadrotorParams& nominal,
                                                             const LadrcGainSet& gains,
                                                             control::EsoDiscretisation discretisation);

}  // namespace ladrc::objectives
