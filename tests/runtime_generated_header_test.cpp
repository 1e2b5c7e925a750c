// The gains.hpp `tune` writes plugs straight into the runtime: a program that includes only
// that header and control/tuned_cascade.hpp, built as C++17 without exceptions, configures
// exactly the cascade the simulator flies for the same job and gains, and reads the airframe's
// fields beyond the controller's nine (idle speed, rotor inertia, motor lag, delay) as the job set them.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "config/gains_file.hpp"
#include "config/job.hpp"
#include "objectives/controller_setup.hpp"
#include "test_support.hpp"
#include "tuning/tune_outputs.hpp"
#include "tuning/tuner.hpp"

namespace ladrc::app {
namespace {

// Prints, in hex floating point (exact), every value of the configured cascade that the
// simulator's configuration also has.
constexpr const char* kProgram = R"(#include <cstdio>
#include "control/tuned_cascade.hpp"
#include "gains.hpp"
int main() {
  ladrc::control::LadrcCascade<double> cascade;
  if (!ladrc::control::configure_tuned(cascade, my_gains::kTuned)) return 3;
  const auto& c = cascade.config();
  for (const auto& g : c.gains) std::printf("%a %a %a\n", g.b0, g.w0, g.wc);
  std::printf("%a %a %d\n", c.sample_time, c.hover_thrust, static_cast<int>(c.discretisation));
  const auto& l = c.limits;
  std::printf("%a %a %a %a %a %a %a\n", l.horizontal_speed_max, l.vertical_speed_max, l.tilt_max, l.thrust_max,
              l.roll_torque_max, l.pitch_torque_max, l.yaw_torque_max);
  const auto& a = my_gains::kTuned.airframe;  // what a simulator of the target flies besides
  std::printf("%a %a %a %a %d\n", a.rotor_speed_min, a.rotor_inertia, a.motor_time_constant, a.rotor_accel_max,
              a.measurement_delay);
  return 0;
}
)";

std::vector<double> expected_values(const control::CascadeConfig<double>& c) {
  std::vector<double> v;
  for (const auto& g : c.gains) v.insert(v.end(), {g.b0, g.w0, g.wc});
  v.insert(v.end(), {c.sample_time, c.hover_thrust, double(static_cast<int>(c.discretisation))});
  const auto& l = c.limits;
  v.insert(v.end(), {l.horizontal_speed_max, l.vertical_speed_max, l.tilt_max, l.thrust_max, l.roll_torque_max,
                     l.pitch_torque_max, l.yaw_torque_max});
  return v;
}

TEST(RuntimeGeneratedHeader, HeaderConfiguresTheSimulatorsCascadeInACxx17NoExceptionsBuild) {
  config::Job job;
  job.name = "integration";
  job.header_namespace = "my_gains";
  job.eso = control::EsoDiscretisation::kEuler;  // every field off its default, so none is lost
  job.plant.mass = 2.1;
  job.plant.sample_time = 0.005;
  job.plant.rotor_speed_max = 1000.0;
  job.plant.rotor_speed_min = 150.0;
  job.plant.rotor_inertia = 4.5e-5;
  job.plant.motor_time_constant = 0.025;
  job.plant.rotor_accel_max = 3.0e4;
  job.plant.measurement_delay = 3;
  tuning::TuneOutcome outcome;
  outcome.gains = config::hand_picked_gains().ladrc;
  outcome.gains[control::loop_index(control::Loop::kTheta)] = {123.456789012345, 98.7654321, 31.4159265358979};
  outcome.tuned_by[control::loop_index(control::Loop::kTheta)] = "x";

  testing::TempDir dir;
  dir.write("gains.hpp", tuning::gains_header(job, outcome));
  dir.write("main.cpp", kProgram);
  const std::string compile = "c++ -std=c++17 -fno-exceptions -fno-rtti -Wall -Wextra -Werror -I" + dir.file("") +
                              " -I" + testing::source_path("") + " " + dir.file("main.cpp") + " -o " + dir.file("app") +
                              " 2>&1";
  ASSERT_EQ(std::system(compile.c_str()), 0) << compile;
  FILE* pipe = popen(dir.file("app").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string printed;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) printed += buffer;
  ASSERT_EQ(pclose(pipe), 0) << printed;

  std::vector<double> got;
  std::istringstream in(printed);
  for (std::string token; in >> token;) got.push_back(std::strtod(token.c_str(), nullptr));
  const auto simulator = objectives::make_ladrc_cascade(job.plant, outcome.gains, job.eso);
  std::vector<double> want = expected_values(simulator.config());
  want.insert(want.end(), {job.plant.rotor_speed_min, job.plant.rotor_inertia, job.plant.motor_time_constant,
                           job.plant.rotor_accel_max, double(job.plant.measurement_delay)});
  ASSERT_EQ(got.size(), want.size()) << printed;
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(got[i], want[i]) << "value " << i << "\n" << printed;
}

}  // namespace
}  // namespace ladrc::app
