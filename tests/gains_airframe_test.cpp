// gains.json's "airframe" section (docs/jobs.md, "gains.json"): tune writes the job's
// airframe of record as a pasteable plant block, rotor_speed_max resolved; the gains loader
// reads it back to the same parameters, refuses a bad value at its key, and still reads a
// file without it. gains.hpp's kAirframe carries the same airframe, the appended fields too.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "config/gains_file.hpp"
#include "config/input_error.hpp"
#include "config/plant_keys.hpp"
#include "tune_test_support.hpp"
#include "tuning/tune_outputs.hpp"

namespace ladrc {
namespace {

using nlohmann::json;

config::Job job_off_table1() {
  config::Job job = testing::tiny_job();
  // Every key off its default, so that none is lost on the way.
  plant::QuadrotorParams& p = job.plant;
  p.mass = 0.9;
  p.gravity = 9.81;
  p.arm_length = 0.17;
  p.thrust_coeff = 8e-6;
  p.torque_coeff = 1.3e-7;
  p.inertia_x = 0.006;
  p.inertia_y = 0.0065;
  p.inertia_z = 0.011;
  p.rotor_inertia = 3e-5;
  p.sample_time = 0.004;
  p.rotor_speed_max = 0.0;  // the default, written resolved
  p.rotor_speed_min = 120.0;
  p.motor_time_constant = 0.03;
  p.rotor_accel_max = 20000.0;
  p.measurement_delay = 2;
  p.substeps = 3;
  return job;
}

json written_gains(const config::Job& job) {
  tuning::TuneOutcome outcome;
  outcome.gains = job.initial_gains;
  return tuning::gains_json(job, outcome);
}

TEST(GainsAirframe, TuneWritesEveryPlantKeyWithTheResolvedRotorLimit) {
  const config::Job job = job_off_table1();
  const json airframe = written_gains(job)["airframe"];
  EXPECT_EQ(airframe.size(), config::kPlantKeys.size());
  for (std::string_view key : config::kPlantKeys) {
    ASSERT_TRUE(airframe.contains(std::string(key))) << key;
    if (key != "rotor_speed_max") {
      EXPECT_EQ(airframe[std::string(key)].get<double>(), *config::plant_value(job.plant, key)) << key;
    }
  }
  EXPECT_EQ(airframe["rotor_speed_max"].get<double>(), job.plant.max_rotor_speed());
  EXPECT_GT(airframe["rotor_speed_max"].get<double>(), 0.0);
}

TEST(GainsAirframe, LoaderReadsTheSectionBackToTheSameAirframe) {
  const config::Job job = job_off_table1();
  const config::GainsFile g = config::parse_gains(written_gains(job), "g.json");
  ASSERT_TRUE(g.airframe.has_value());
  EXPECT_TRUE(config::differing_plant_keys(job.plant, *g.airframe).empty())
      << config::describe_plant_changes(job.plant, *g.airframe, config::differing_plant_keys(job.plant, *g.airframe));
  EXPECT_TRUE(config::overlay(config::hand_picked_gains(), g).airframe.has_value());
}

TEST(GainsAirframe, FileWithoutTheSectionStillLoadsWithoutAnAirframe) {
  json old = written_gains(job_off_table1());
  old.erase("airframe");
  EXPECT_FALSE(config::parse_gains(old, "old.json").airframe.has_value());
  EXPECT_FALSE(config::hand_picked_gains().airframe.has_value());
}

TEST(GainsAirframe, BadValueOrUnknownKeyInTheSectionIsRefusedNamingTheKey) {
  const auto refusal = [](const json& g) {
    try {
      config::parse_gains(g, "g.json");
    } catch (const config::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  json g = written_gains(job_off_table1());
  g["airframe"]["mass"] = -1.0;
  EXPECT_NE(refusal(g).find("g.json:/airframe/mass: must be positive"), std::string::npos) << refusal(g);
  g = written_gains(job_off_table1());
  g["airframe"]["measurement_delay"] = 99;
  EXPECT_NE(refusal(g).find("g.json:/airframe/measurement_delay:"), std::string::npos) << refusal(g);
  g = written_gains(job_off_table1());
  g["airframe"]["masss"] = 1.0;
  EXPECT_NE(refusal(g).find("/airframe/masss: unknown key \"masss\" (did you mean \"mass\"?)"), std::string::npos)
      << refusal(g);
  g["airframe"] = "paper";
  EXPECT_NE(refusal(g).find("g.json:/airframe: must be an object"), std::string::npos) << refusal(g);
}

TEST(GainsAirframe, HeaderAirframeAppendsTheNewFieldsInTheirOrder) {
  const config::Job job = job_off_table1();
  tuning::TuneOutcome outcome;
  outcome.gains = job.initial_gains;
  const std::string header = tuning::gains_header(job, outcome);
  const std::string expected = "kAirframe{0.9, 9.81, 0.17, 8e-06, 1.3e-07, 0.006, 0.0065, 0.011, " +
                               config::shortest(job.plant.max_rotor_speed()) + ", 120, 3e-05, 0.03, 20000, 2};";
  EXPECT_NE(header.find(expected), std::string::npos) << header;
  EXPECT_NE(header.find("kSampleTime = 0.004;"), std::string::npos) << header;
  EXPECT_NE(header.find("  int measurement_delay;"), std::string::npos) << header;
}

}  // namespace
}  // namespace ladrc
