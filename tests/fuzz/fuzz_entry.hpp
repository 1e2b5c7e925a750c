#pragma once
// The entry points the libFuzzer targets (fuzz_*.cpp) and the regression test
// (tests/fuzz_regression_test.cpp) share, so that a replayed crash goes through exactly the
// code the fuzzer found it in.
//
// Contract under test: any byte string fed to a parser either loads or throws config::InputError
// (exit code 2 in the CLI). Anything else escaping — another exception, a crash, a sanitizer
// report — is a finding.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "config/gains_file.hpp"
#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "config/json_reader.hpp"
#include "config/scenario_loader.hpp"
#include "objectives/controller_setup.hpp"
#include "simulation/prepared_scenario.hpp"
#include "tuning/stage_setup.hpp"

namespace ladrc::fuzz {

enum class Outcome { kAccepted, kRefused };

// A job's text; relative scenario and gains paths resolve among the embedded configs
// (base_dir ""), so a run touches no file and every referenced scenario is a shipped one.
// Each stage is then built as `tune` and `compare` build it (scenarios prepared for flight,
// noise realised), since a job can change what its scenarios fly (plant.sample_time).
inline Outcome job_text(std::string_view text) {
  try {
    const config::Job job = config::parse_job(std::string(text), "fuzz-job.json", "");
    for (const config::StageSpec& stage : job.stages)
      (void)tuning::make_stage_objective(job, stage, job.initial_gains, 1);
    return Outcome::kAccepted;
  } catch (const config::InputError&) {
    return Outcome::kRefused;
  }
}

// A scenario file's text, read as `simulate` reads it (config::load_scenario on disk), then
// prepared for flight: simulate turns prepare_scenario's std::invalid_argument into exit 2,
// so both are refusals; anything else is not.
inline Outcome scenario_text(std::string_view text) {
  try {
    const config::LoadedScenario loaded = config::load_scenario_text(std::string(text), "fuzz-scenario.json");
    try {
      (void)simulation::prepare_scenario(loaded.scenario, loaded.plant);
    } catch (const std::invalid_argument&) {
      return Outcome::kRefused;
    }
    return Outcome::kAccepted;
  } catch (const config::InputError&) {
    return Outcome::kRefused;
  }
}

// A gains file's text, overlaid on the hand-picked set and built into both cascades, as
// `simulate --gains` does (which maps the builders' std::invalid_argument to exit 2).
inline Outcome gains_text(std::string_view text) {
  try {
    const config::GainsFile g = config::overlay(
        config::hand_picked_gains(),
        config::parse_gains(config::parse_json_text(std::string(text), "fuzz-gains.json"), "fuzz-gains.json"));
    try {
      const plant::QuadrotorParams nominal;
      (void)objectives::make_ladrc_cascade(nominal, g.ladrc, control::EsoDiscretisation::kZeroOrderHold);
      (void)objectives::make_ladrc_cascade(nominal, g.ladrc, control::EsoDiscretisation::kEuler);
      (void)objectives::make_pid_cascade(nominal, g.pid);
    } catch (const std::invalid_argument&) {
      return Outcome::kRefused;
    }
    return Outcome::kAccepted;
  } catch (const config::InputError&) {
    return Outcome::kRefused;
  }
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace ladrc::fuzz
