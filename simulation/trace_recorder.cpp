#include "simulation/trace_recorder.hpp"

namespace ladrc::simulation {

TraceRecorder::TraceRecorder(const PreparedScenario& p, int steps, bool with_observer_estimates)
    : prepared_(&p), with_estimates_(with_observer_estimates) {
  columns_.emplace_back("t");
  for (const char* s : plant::kStateNames) columns_.emplace_back(s);
  for (int i = 1; i <= 4; ++i) columns_.push_back("w" + std::to_string(i));
  for (int i = 1; i <= 4; ++i) columns_.push_back("alpha" + std::to_string(i));
  for (const char* c : kChannelNames) columns_.push_back(std::string(c) + "_ref");
  for (const char* c : {"vx_ref", "vy_ref", "vz_ref", "ux_ref", "uy_ref"}) columns_.emplace_back(c);
  for (const char* s : plant::kStateNames) columns_.push_back(std::string(s) + "_meas");
  for (int i = 1; i <= 4; ++i) columns_.push_back("U" + std::to_string(i));
  if (with_estimates_) {
    for (control::Loop l : control::kAllLoops) columns_.push_back(std::string("f_") + control::loop_name(l));
  }
  for (int i = 1; i <= 4; ++i) columns_.push_back("Uc" + std::to_string(i));
  for (int i = 1; i <= 4; ++i) columns_.push_back("wa" + std::to_string(i));
  for (const char* instant : {"", "_mid", "_end"}) {
    for (int i = 1; i <= 6; ++i) columns_.push_back("W" + std::to_string(i) + instant);
  }
  const plant::QuadrotorParams& q = p.plant.params();
  plant_parameters_ = {{"mass", q.mass},
                       {"gravity", q.gravity},
                       {"arm_length", q.arm_length},
                       {"thrust_coeff", q.thrust_coeff},
                       {"torque_coeff", q.torque_coeff},
                       {"inertia_x", q.inertia_x},
                       {"inertia_y", q.inertia_y},
                       {"inertia_z", q.inertia_z},
                       {"rotor_inertia", q.rotor_inertia},
                       {"sample_time", q.sample_time},
                       {"rotor_speed_max", q.rotor_speed_max},
                       {"rotor_speed_min", q.rotor_speed_min},
                       {"motor_time_constant", q.motor_time_constant},
                       {"rotor_accel_max", q.rotor_accel_max},
                       {"measurement_delay", static_cast<double>(q.measurement_delay)},
                       {"substeps", static_cast<double>(q.substeps)},
                       {"mass_scale", p.scenario.variation.mass_scale},
                       {"inertia_scale", p.scenario.variation.inertia_scale}};
  values_.reserve(static_cast<std::size_t>(steps) * columns_.size());
}

}  // namespace ladrc::simulation
