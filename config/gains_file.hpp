#pragma once
// The gains file of DESIGN.md section 4 ("format": "ladrc-gains", "version": 1): LADRC
// gains per loop under "controllers", PID baseline gains under "pid" (optional), the airframe
// the gains were tuned for under "airframe" (optional: files from before it, and hand-written
// ones, have none), and the provenance of how they were made.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "config/json_reader.hpp"
#include "control/loops.hpp"
#include "control/pid_cascade.hpp"
#include "objectives/controller_setup.hpp"
#include "plant/quadrotor_params.hpp"

namespace ladrc::config {

using objectives::PidGainSet;

struct GainsFile {
  objectives::LadrcGainSet ladrc{};
  std::array<bool, control::kLoopCount> has_ladrc{};  // loop present in "controllers"
  PidGainSet pid{};
  std::array<bool, control::kLoopCount> has_pid{};  // loop present in "pid"
  // The airframe the gains were tuned for ("airframe", the keys of a job's plant block, read
  // as one over Table 1); simulate and report fly it unless a scenario sets its own keys.
  std::optional<plant::QuadrotorParams> airframe;
  Json provenance;     // as read, for display
  std::string source;  // file name or "built-in"
};

// Throws InputError naming the file and field for every problem.
GainsFile parse_gains(const Json& json, const std::string& source);
GainsFile load_gains_file(const std::string& path);
// The hand-picked set compiled in from configs/gains/hand_picked.json.
const GainsFile& hand_picked_gains();

// `over`'s loops replace `base`'s; loops `over` lacks keep `base`'s values. The airframe,
// provenance and source are `over`'s.
GainsFile overlay(const GainsFile& base, const GainsFile& over);

}  // namespace ladrc::config
