#pragma once
// The keys of a `plant` block (docs/jobs.md, "Plant"), by name: what a job's plant block, an
// airframe file (configs/airframes/*.json), a scenario's plant overrides and gains.json's
// "airframe" section all spell the same way. One table, so that a key added to the plant is
// written to gains.json, compared by validate's override note and read back alike.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/json_reader.hpp"
#include "plant/quadrotor_params.hpp"

namespace ladrc::config {

// In the order gains.json writes them (the order of the design's Table 1, then the limits and
// the realism keys, then the integration setting).
inline constexpr std::array<std::string_view, 16> kPlantKeys{"mass",
                                                             "gravity",
                                                             "arm_length",
                                                             "thrust_coeff",
                                                             "torque_coeff",
                                                             "inertia_x",
                                                             "inertia_y",
                                                             "inertia_z",
                                                             "rotor_inertia",
                                                             "sample_time",
                                                             "rotor_speed_max",
                                                             "rotor_speed_min",
                                                             "motor_time_constant",
                                                             "rotor_accel_max",
                                                             "measurement_delay",
                                                             "substeps"};

bool is_plant_key(std::string_view key);
// The value of `key` in `p` as a job file spells it (rotor_speed_max as set, 0 = default);
// nullopt for a name that is no plant key.
std::optional<double> plant_value(const plant::QuadrotorParams& p, std::string_view key);

// Every plant key of `p` as one JSON object that a job's "plant" block accepts unchanged,
// with rotor_speed_max resolved (never 0: the value that was flown).
Json plant_json(const plant::QuadrotorParams& p);

// The plant keys on which `over` differs from `base` (rotor_speed_max compared resolved), in
// kPlantKeys order.
std::vector<std::string> differing_plant_keys(const plant::QuadrotorParams& base, const plant::QuadrotorParams& over);

// `v` in its shortest round-trip form (0.004, 1.731), as outputs write numbers.
std::string shortest(double v);

// "mass 1.731 -> 0.9, sample_time 0.01 -> 0.004": each key with its value in `base` then in
// `over`, at full precision.
std::string describe_plant_changes(const plant::QuadrotorParams& base, const plant::QuadrotorParams& over,
                                   const std::vector<std::string>& keys);

}  // namespace ladrc::config
