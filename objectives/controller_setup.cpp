#include "objectives/controller_setup.hpp"

#include <cmath>
#include <string>

namespace ladrc::objectives {

std::array<double, control::kLoopCount> nominal_b0(const plant::QuadrotorParams& p) {
  using control::Loop;
  using control::loop_index;
  std::array<double, control::kLoopCount> b0{};
  b0[loop_index(Loop::kX)] = 1.0;
  b0[loop_index(Loop::kY)] = 1.0;
  b0[loop_index(Loop::kZ)] = 1.0;
  b0[loop_index(Loop::kVx)] = p.gravity;
  b0[loop_index(Loop::kVy)] = p.gravity;
  b0[loop_index(Loop::kVz)] = 1.0 / p.mass;
  b0[loop_index(Loop::kTheta)] = 1.0 / p.inertia_y;
  b0[loop_index(Loop::kPhi)] = 1.0 / p.inertia_x;
  b0[loop_index(Loop::kPsi)] = 1.0 / p.inertia_z;
  return b0;
}

control::LadrcCascade<double> make_ladrc_cascade(const plant::QuadrotorParams& nominal, const LadrcGainSet& gains,
                                                 control::EsoDiscretisation discretisation) {
  for (control::Loop loop : control::kAllLoops) {
    const control::LadrcGains<double>& g = gains[control::loop_index(loop)];
    for (double v : {g.b0, g.w0, g.wc}) {
      if (!std::isfinite(v) || v <= 0.0) {
        throw std::invalid_argument(std::string("gains of loop ") + control::loop_name(loop) +
                                    ": b0, w0 and wc must be positive finite numbers");
      }
    }
  }
  control::LadrcCascade<double> cascade;
  if (!cascade.configure(control::ladrc_cascade_config(nominal.airframe(), gains, nominal.sample_time, discretisation)))
    throw std::invalid_argument("LADRC cascade: configuration refused");
  return cascade;
}

control::PidCascade<double> make_pid_cascade(const plant::QuadrotorParams& nominal, const PidGainSet& gains) {
  control::PidCascade<double> cascade;
  if (!cascade.configure(control::pid_cascade_config(nominal.airframe(), gains, nominal.sample_time))) {
    throw std::invalid_argument("PID cascade: configuration refused (gains must be finite and >= 0)");
  }
  return cascade;
}

}  // namespace ladrc::objectives
