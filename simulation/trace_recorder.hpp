#pragma once
// Records a rollout period by period for the trace CSV of DESIGN.md section 4. Rows go into
// storage reserved before the flight, so recording allocates nothing in the loop.

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "control/ladrc_cascade.hpp"
#include "simulation/closed_loop.hpp"

namespace ladrc::simulation {

class TraceRecorder {
 public:
  // Columns, in order: t, the 12 states, w1..w4 (the commanded rotor speeds after the clamp,
  // held over [t, t+Ts)), alpha1..alpha4, <channel>_ref, the inner setpoints, <state>_meas
  // (what the controller acted on: y[k-d] under a measurement delay d), U1..U4 (the commands
  // sent to the mixer, DESIGN.md section 4: the fault processor's U_A when it is on), then
  // with `with_observer_estimates` the nine LADRC total-disturbance estimates f_<loop>, then
  // Uc1..Uc4, the cascade's commands before the fault processor (equal to U1..U4 when it is
  // off), and last wa1..wa4 (the actual rotor speeds at t, equal to w1..w4 without motor
  // lag) and the disturbance W1..W6 at t, W1_mid..W6_mid at t + h/2 and W1_end..W6_end at
  // t + h, h = Ts/substeps: the instants of the period's first RK4 step (docs/scenarios.md).
  // `p` outlives the recorder; storage for `steps` rows is reserved.
  TraceRecorder(const PreparedScenario& p, int steps, bool with_observer_estimates);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<double>& values() const { return values_; }  // row-major
  int rows() const { return static_cast<int>(values_.size() / columns_.size()); }
  // The true plant as flown (the scenario's variation applied): every QuadrotorParams field
  // by its job key (rotor_speed_max resolved), then the variation's mass_scale and
  // inertia_scale. The trace CSV's `#` lines.
  const std::vector<std::pair<std::string, double>>& plant_parameters() const { return plant_parameters_; }

  template <class State>
  void record(const PeriodRecord<State>& r) {
    push(r.t);
    for (int i = 0; i < plant::kStateSize; ++i) push(r.state[i]);
    for (int i = 0; i < 4; ++i) push(r.rotor_speeds[i]);
    for (int i = 0; i < 4; ++i) push(r.effectiveness[i]);
    for (int c = 0; c < kChannelCount; ++c) {
      // phi_ref and theta_ref are the attitude setpoints the angle loops received: the
      // reference in attitude mode, the rotated tilt command in position mode.
      if (c == static_cast<int>(Channel::kPhi))
        push(r.command.phi_ref);
      else if (c == static_cast<int>(Channel::kTheta))
        push(r.command.theta_ref);
      else
        push(r.references[c]);
    }
    push(r.command.vx_ref);
    push(r.command.vy_ref);
    push(r.command.vz_ref);
    push(r.command.ux);
    push(r.command.uy);
    for (double control::Measurement<double>::*signal : control::kMeasurementSignals<double>) {
      push(r.measurement.*signal);  // the _meas columns, in state order
    }
    for (int i = 0; i < 4; ++i) push(r.mixer_command[i]);
    if constexpr (std::is_same_v<State, control::LadrcCascade<double>::State>) {
      if (with_estimates_) {
        for (control::Loop l : control::kAllLoops)
          push(control::LadrcCascade<double>::disturbance_estimate(r.controller_state, l));
      }
    }
    for (int i = 0; i < 4; ++i) push(r.command.U[i]);
    for (int i = 0; i < 4; ++i) push(r.actual_rotor_speeds[i]);
    const plant::QuadrotorParams& plant = prepared_->plant.params();
    const plant::StageTimes at = plant::stage_times(r.t, plant.sample_time, plant.substeps, 0);
    for (const double instant : {at.start, at.mid, at.end}) {
      const plant::ForceVector w = prepared_->scenario.disturbances.evaluate(instant);
      for (int i = 0; i < 6; ++i) push(w[i]);
    }
  }

 private:
  void push(double v) { values_.push_back(v); }

  const PreparedScenario* prepared_;
  std::vector<std::string> columns_;
  std::vector<double> values_;
  std::vector<std::pair<std::string, double>> plant_parameters_;
  bool with_estimates_;
};

}  // namespace ladrc::simulation
