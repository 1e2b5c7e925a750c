#include "config/plant_keys.hpp"

#include <algorithm>
#include <charconv>

namespace ladrc::config {

bool is_plant_key(std::string_view key) {
  return std::find(kPlantKeys.begin(), kPlantKeys.end(), key) != kPlantKeys.end();
}

std::optional<double> plant_value(const plant::QuadrotorParams& p, std::string_view key) {
  if (key == "mass") return p.mass;
  if (key == "gravity") return p.gravity;
  if (key == "arm_length") return p.arm_length;
  if (key == "thrust_coeff") return p.thrust_coeff;
  if (key == "torque_coeff") return p.torque_coeff;
  if (key == "inertia_x") return p.inertia_x;
  if (key == "inertia_y") return p.inertia_y;
  if (key == "inertia_z") return p.inertia_z;
  if (key == "rotor_inertia") return p.rotor_inertia;
  if (key == "sample_time") return p.sample_time;
  if (key == "rotor_speed_max") return p.rotor_speed_max;
  if (key == "rotor_speed_min") return p.rotor_speed_min;
  if (key == "motor_time_constant") return p.motor_time_constant;
  if (key == "rotor_accel_max") return p.rotor_accel_max;
  if (key == "measurement_delay") return static_cast<double>(p.measurement_delay);
  if (key == "substeps") return static_cast<double>(p.substeps);
  return std::nullopt;
}

namespace {

// rotor_speed_max as flown: 0 means the default, which two plants may reach either way.
double flown_value(const plant::QuadrotorParams& p, std::string_view key) {
  return key == "rotor_speed_max" ? p.max_rotor_speed() : *plant_value(p, key);
}

}  // namespace

std::string shortest(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

Json plant_json(const plant::QuadrotorParams& p) {
  // nlohmann's object sorts its keys when dumped; the order of kPlantKeys is for messages.
  Json out = Json::object();
  for (std::string_view key : kPlantKeys) {
    const std::string k(key);
    if (key == "measurement_delay")
      out[k] = p.measurement_delay;
    else if (key == "substeps")
      out[k] = p.substeps;
    else
      out[k] = flown_value(p, key);
  }
  return out;
}

std::vector<std::string> differing_plant_keys(const plant::QuadrotorParams& base, const plant::QuadrotorParams& over) {
  std::vector<std::string> keys;
  for (std::string_view key : kPlantKeys) {
    if (flown_value(base, key) != flown_value(over, key)) keys.emplace_back(key);
  }
  return keys;
}

std::string describe_plant_changes(const plant::QuadrotorParams& base, const plant::QuadrotorParams& over,
                                   const std::vector<std::string>& keys) {
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    out += (i ? ", " : "") + keys[i] + " " + shortest(flown_value(base, keys[i])) + " -> " +
           shortest(flown_value(over, keys[i]));
  }
  return out;
}

}  // namespace ladrc::config
