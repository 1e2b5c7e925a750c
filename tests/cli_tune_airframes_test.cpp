// The real airframes' shipped gains (configs/gains/<airframe>_tuned.json) are what their jobs
// tune today (docs/airframes.md): a change to the flight, the cost or the optimiser that moves
// them fails here until the files are regenerated with
//   build/bin/ladrc-tune tune configs/<airframe>.json --out DIR && cp DIR/gains.json
//   configs/gains/<airframe>_tuned.json
// and their airframe section is the airframe file's.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "test_support.hpp"

namespace {

using namespace ladrc::testing;
using nlohmann::json;

void expect_shipped_gains_are_what_the_job_tunes(const std::string& name) {
  TempDir dir;
  const auto r =
      run_cli("tune " + source_path("configs/" + name + ".json") + " --threads 2 --quiet --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json tuned = json::parse(read_text(dir.file("out/gains.json")));
  const json shipped = json::parse(read_text(source_path("configs/gains/" + name + "_tuned.json")));
  for (const char* section : {"controllers", "fixed", "cost", "airframe"})
    EXPECT_EQ(tuned[section], shipped[section]) << section << " of configs/gains/" << name << "_tuned.json";
  const json airframe = json::parse(read_text(source_path("configs/airframes/" + name + ".json")));
  for (const char* key : {"mass", "inertia_x", "sample_time", "motor_time_constant", "measurement_delay",
                          "rotor_speed_min", "rotor_speed_max"})
    EXPECT_EQ(shipped["airframe"][key], airframe[key]) << key;
}

TEST(CliTuneAirframes, CrazyflieShippedGainsAreWhatItsJobTunes) {
  expect_shipped_gains_are_what_the_job_tunes("crazyflie");
}

TEST(CliTuneAirframes, F450ShippedGainsAreWhatItsJobTunes) { expect_shipped_gains_are_what_the_job_tunes("f450"); }

}  // namespace
