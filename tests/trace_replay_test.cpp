// The trace of `simulate` replayed through an independent RK4 of DESIGN.md section 2's
// equations and docs/model.md's motor law, written here from the design rather than from
// plant/: every state of every row must follow from the previous row's state, rotor speeds
// (commanded w and actual wa), effectiveness and disturbances W, with the plant's parameters
// read from the trace's `#` lines -- the trace alone, never the scenario file.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace {

using State = std::array<double, 12>;
using Rotors = std::array<double, 4>;
using Forces = std::array<double, 6>;

// The plant as the trace's `#` lines describe it.
struct Plant {
  double m, g, l, b, d, jx, jy, jz, jr, ts, tau, accel_max;
  int substeps;
};

State rhs(const Plant& p, const State& x, const Rotors& w, const Rotors& alpha, const Forces& dist) {
  double s[4];
  for (int i = 0; i < 4; ++i) s[i] = alpha[i] * w[i] * w[i];
  const double u1 = p.b * (s[0] + s[1] + s[2] + s[3]);
  const double u2 = p.b * p.l * (s[0] - s[1] - s[2] + s[3]);
  const double u3 = p.b * p.l * (-s[0] - s[1] + s[2] + s[3]);
  const double u4 = p.d * (-s[0] + s[1] - s[2] + s[3]);
  const double omega = w[0] - w[1] + w[2] - w[3];
  const double phi = x[0], dphi = x[1], theta = x[2], dtheta = x[3], psi = x[4], dpsi = x[5];
  State f{};
  f[0] = dphi;
  f[1] = (p.jy - p.jz) / p.jx * dtheta * dpsi + p.jr / p.jx * omega * dtheta + u2 / p.jx + dist[0];
  f[2] = dtheta;
  f[3] = (p.jz - p.jx) / p.jy * dphi * dpsi - p.jr / p.jy * omega * dphi + u3 / p.jy + dist[1];
  f[4] = dpsi;
  f[5] = (p.jx - p.jy) / p.jz * dphi * dtheta + u4 / p.jz + dist[2];
  f[6] = x[7];
  f[7] = (std::cos(phi) * std::sin(theta) * std::cos(psi) + std::sin(phi) * std::sin(psi)) * u1 / p.m + dist[3];
  f[8] = x[9];
  f[9] = (std::cos(phi) * std::sin(theta) * std::sin(psi) - std::sin(phi) * std::cos(psi)) * u1 / p.m + dist[4];
  f[10] = x[11];
  f[11] = std::cos(phi) * std::cos(theta) * u1 / p.m - p.g + dist[5];
  return f;
}

// First-order motors with an optional acceleration limit: dwa/dt = clamp((w - wa)/tau, -a, a).
Rotors motor_rhs(const Plant& p, const Rotors& w, const Rotors& wa) {
  Rotors r;
  for (int i = 0; i < 4; ++i) {
    r[i] = (w[i] - wa[i]) / p.tau;
    if (p.accel_max > 0) r[i] = std::min(std::max(r[i], -p.accel_max), p.accel_max);
  }
  return r;
}

template <class A>
A plus(const A& a, const A& k, double h) {
  A r;
  for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] + h * k[i];
  return r;
}

// One period of one RK4 step over (x, wa): without lag the rotors turn at w all period.
void rk4(const Plant& p, State& x, Rotors& wa, const Rotors& w, const Rotors& alpha, const Forces& w0,
         const Forces& w_mid, const Forces& w1) {
  const bool lag = p.tau > 0;
  const double h = p.ts;
  const Rotors& wa1 = lag ? wa : w;
  const State k1 = rhs(p, x, wa1, alpha, w0);
  const Rotors r1 = lag ? motor_rhs(p, w, wa1) : Rotors{};
  const Rotors wa2 = lag ? plus(wa, r1, h / 2) : w;
  const State k2 = rhs(p, plus(x, k1, h / 2), wa2, alpha, w_mid);
  const Rotors r2 = lag ? motor_rhs(p, w, wa2) : Rotors{};
  const Rotors wa3 = lag ? plus(wa, r2, h / 2) : w;
  const State k3 = rhs(p, plus(x, k2, h / 2), wa3, alpha, w_mid);
  const Rotors r3 = lag ? motor_rhs(p, w, wa3) : Rotors{};
  const Rotors wa4 = lag ? plus(wa, r3, h) : w;
  const State k4 = rhs(p, plus(x, k3, h), wa4, alpha, w1);
  const Rotors r4 = lag ? motor_rhs(p, w, wa4) : Rotors{};
  for (int i = 0; i < 12; ++i) x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  for (int i = 0; i < 4; ++i) wa[i] = lag ? wa[i] + h / 6 * (r1[i] + 2 * r2[i] + 2 * r3[i] + r4[i]) : w[i];
}

struct Csv {
  std::map<std::string, double> parameters;  // the `#` lines: name = value
  std::map<std::string, int> column;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const { return rows[row][column.at(name)]; }
};

Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
    const std::size_t eq = line.find(" = ");
    if (eq != std::string::npos) csv.parameters[line.substr(2, eq - 2)] = std::stod(line.substr(eq + 3));
  }
  std::istringstream header(line);
  std::string name;
  for (int i = 0; std::getline(header, name, ','); ++i) csv.column[name] = i;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

Plant plant_of(const Csv& csv) {
  const auto& q = csv.parameters;
  return {q.at("mass"),
          q.at("gravity"),
          q.at("arm_length"),
          q.at("thrust_coeff"),
          q.at("torque_coeff"),
          q.at("inertia_x"),
          q.at("inertia_y"),
          q.at("inertia_z"),
          q.at("rotor_inertia"),
          q.at("sample_time"),
          q.at("motor_time_constant"),
          q.at("rotor_accel_max"),
          static_cast<int>(q.at("substeps"))};
}

const char* const kStates[12] = {"phi", "dphi", "theta", "dtheta", "psi", "dpsi", "x", "dx", "y", "dy", "z", "dz"};

Csv simulate(const std::string& scenario, const std::string& options = "") {
  ladrc::testing::TempDir dir;
  const std::string trace = dir.file("trace.csv");
  const auto result = ladrc::testing::run_cli("simulate " + scenario + " " + options + " --quiet --trace " + trace);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return parse_csv(ladrc::testing::read_text(trace));
}

// The largest error of the replayed states and actual rotor speeds over the trace, each
// relative to the largest magnitude that state reaches in the trace (states that stay near 0,
// such as an unexcited roll rate of 1e-19, would otherwise divide by nothing).
double worst_relative_replay_error(const Csv& csv, const std::string& what) {
  EXPECT_GT(csv.rows.size(), 100u) << what;
  for (const char* required : {"t", "w1", "w4", "wa1", "wa4", "alpha1", "alpha4", "W1", "W6", "W1_mid", "W6_mid",
                               "W1_end", "W6_end", "x_ref", "psi_ref", "phi_meas", "z_meas", "U1", "U4"}) {
    EXPECT_TRUE(csv.column.count(required)) << what << ": trace lacks column " << required;
    if (!csv.column.count(required)) return INFINITY;
  }
  const Plant p = plant_of(csv);
  // Every shipped scenario flies one RK4 step per period, whose three stage instants are the
  // W columns; more substeps would evaluate W at instants the trace does not carry.
  EXPECT_EQ(p.substeps, 1) << what;
  EXPECT_EQ(csv.rows.front()[csv.column.at("t")], 0.0) << what;
  std::array<double, 16> scale{};
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    for (int i = 0; i < 12; ++i) scale[i] = std::max(scale[i], std::abs(csv.at(k, kStates[i])));
    for (int i = 0; i < 4; ++i)
      scale[12 + i] = std::max(scale[12 + i], std::abs(csv.at(k, "wa" + std::to_string(i + 1))));
  }
  for (double& s : scale) s = std::max(s, 1e-300);
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < csv.rows.size(); ++k) {
    State x;
    for (int i = 0; i < 12; ++i) x[i] = csv.at(k, kStates[i]);
    Rotors w, wa, alpha;
    for (int i = 0; i < 4; ++i) {
      const std::string n = std::to_string(i + 1);
      w[i] = csv.at(k, "w" + n);
      wa[i] = csv.at(k, "wa" + n);
      alpha[i] = csv.at(k, "alpha" + n);
    }
    Forces w0, w_mid, w1;
    for (int i = 0; i < 6; ++i) {
      const std::string n = "W" + std::to_string(i + 1);
      w0[i] = csv.at(k, n);
      w_mid[i] = csv.at(k, n + "_mid");
      w1[i] = csv.at(k, n + "_end");
    }
    if (p.tau == 0) {
      for (int i = 0; i < 4; ++i) EXPECT_EQ(wa[i], w[i]) << what << ": without lag the rotors turn at their command";
    }
    rk4(p, x, wa, w, alpha, w0, w_mid, w1);
    for (int i = 0; i < 12; ++i) worst = std::max(worst, std::abs(x[i] - csv.at(k + 1, kStates[i])) / scale[i]);
    // Without lag the next row's wa is its own command, not a state carried over.
    for (int i = 0; i < 4 && p.tau > 0; ++i) {
      worst = std::max(worst, std::abs(wa[i] - csv.at(k + 1, "wa" + std::to_string(i + 1))) / scale[12 + i]);
    }
  }
  return worst;
}

// Same algorithm, same inputs: agreement is at rounding level (the plant's sin and cos are
// within 1.5 units in the last place of the C library's), far inside the 1e-6 the design asks.
constexpr double kReplayTolerance = 1e-12;

class ShippedScenarioReplay : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScenarioReplay, TraceAloneReplaysThroughAnIndependentRk4) {
  const std::string name = GetParam();
  const Csv csv = simulate(ladrc::testing::source_path("configs/scenarios/" + name + ".json"));
  const double worst = worst_relative_replay_error(csv, name);
  EXPECT_LT(worst, kReplayTolerance) << name;
  std::cout << name << ": worst relative replay error " << worst << "\n";
}

INSTANTIATE_TEST_SUITE_P(TraceReplay, ShippedScenarioReplay,
                         ::testing::Values("paper_attitude_steps", "paper_hover_noise", "paper_disturbance",
                                           "paper_mass_plus30", "paper_inertia_minus30", "paper_rotor_fault",
                                           "paper_ellipse", "paper_ellipse_fault"));

TEST(TraceReplay, PidTraceFollowsAnIndependentRk4) {
  const Csv csv = simulate(ladrc::testing::source_path("configs/scenarios/paper_hover_noise.json"), "--controller pid");
  EXPECT_LT(worst_relative_replay_error(csv, "pid"), kReplayTolerance);
}

TEST(TraceReplay, VariationIsAppliedInTheTracesPlantParameters) {
  const Csv mass = simulate(ladrc::testing::source_path("configs/scenarios/paper_mass_plus30.json"));
  EXPECT_NEAR(mass.parameters.at("mass"), 1.3 * 1.731, 1e-12);
  EXPECT_EQ(mass.parameters.at("mass_scale"), 1.3);
  const Csv inertia = simulate(ladrc::testing::source_path("configs/scenarios/paper_inertia_minus30.json"));
  EXPECT_NEAR(inertia.parameters.at("inertia_z"), 0.7 * 1.6580e-2, 1e-15);
  EXPECT_EQ(inertia.parameters.at("mass"), 1.731);
}

// paper_disturbance with the given plant keys (a JSON object's members) added.
std::string realism_scenario(const ladrc::testing::TempDir& dir, const std::string& plant_keys) {
  std::string text = ladrc::testing::read_text(ladrc::testing::source_path("configs/scenarios/paper_disturbance.json"));
  const std::size_t open = text.find('{');
  text.insert(open + 1, "\n  \"plant\": {" + plant_keys + "},");
  return dir.write("realism.json", text);
}

TEST(TraceReplay, LaggedMotorsWithAccelerationLimitIdleAndDelayReplayFromTheTrace) {
  ladrc::testing::TempDir dir;
  const Csv csv = simulate(realism_scenario(dir,
                                            "\"motor_time_constant\": 0.03, \"rotor_accel_max\": 3000, "
                                            "\"measurement_delay\": 2, \"rotor_speed_min\": 300"));
  EXPECT_EQ(csv.parameters.at("motor_time_constant"), 0.03);
  EXPECT_EQ(csv.parameters.at("measurement_delay"), 2);
  const double worst = worst_relative_replay_error(csv, "lag, limit, idle, delay");
  EXPECT_LT(worst, kReplayTolerance);
  std::cout << "lag, limit, idle, delay: worst relative replay error " << worst << " over " << csv.rows.size()
            << " rows\n";
  // The trace shows what the features did: rotors behind their commands, at times at the
  // acceleration limit, commands never below idle, and the controller a delay behind.
  double lag = 0.0;
  bool at_limit = false;
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    for (int i = 1; i <= 4; ++i) {
      const std::string n = std::to_string(i);
      EXPECT_GE(csv.at(k, "w" + n), 300.0) << "row " << k;
      lag = std::max(lag, std::abs(csv.at(k, "w" + n) - csv.at(k, "wa" + n)));
      if (k + 1 < csv.rows.size()) {
        const double rate = (csv.at(k + 1, "wa" + n) - csv.at(k, "wa" + n)) / 0.01;
        at_limit |= std::abs(std::abs(rate) - 3000.0) < 1e-6;
      }
    }
    // z is measured without noise in this scenario (only yaw is noisy): z_meas is z two rows up.
    EXPECT_EQ(csv.at(k, "z_meas"), csv.at(k >= 2 ? k - 2 : 0, "z")) << "row " << k;
  }
  EXPECT_GT(lag, 1.0);
  EXPECT_TRUE(at_limit) << "the acceleration limit never acted";
}

TEST(TraceReplay, IdleAndLagAppearInSimulatesTrace) {
  ladrc::testing::TempDir dir;
  const Csv idle = simulate(realism_scenario(dir, "\"rotor_speed_min\": 620"));
  double lowest = INFINITY;
  for (std::size_t k = 0; k < idle.rows.size(); ++k) {
    for (int i = 1; i <= 4; ++i) lowest = std::min(lowest, idle.at(k, "w" + std::to_string(i)));
  }
  EXPECT_EQ(lowest, 620.0) << "the yaw pulse drives two rotors down to idle, and no lower";
  const Csv lagged = simulate(realism_scenario(dir, "\"motor_time_constant\": 0.05"));
  // The rotors start at hover and follow their commands with a lag: wa differs from w.
  const double hover = std::sqrt(1.731 * 9.7913 / (4 * 1.0792e-5));
  EXPECT_NEAR(lagged.at(0, "wa1"), hover, 1e-9);
  double lag = 0.0;
  for (std::size_t k = 0; k < lagged.rows.size(); ++k)
    lag = std::max(lag, std::abs(lagged.at(k, "w2") - lagged.at(k, "wa2")));
  EXPECT_GT(lag, 1.0);
}

TEST(TraceReplay, RotorFaultTraceRecordsTheEffectivenessInForce) {
  const Csv csv = simulate(ladrc::testing::source_path("configs/scenarios/paper_rotor_fault.json"));
  const int t = csv.column.at("t"), a1 = csv.column.at("alpha1"), a2 = csv.column.at("alpha2");
  for (const auto& row : csv.rows) {
    EXPECT_EQ(row[a1], row[t] < 20.0 - 1e-9 ? 1.0 : 0.8) << "t = " << row[t];
    EXPECT_EQ(row[a2], 1.0);
  }
}

}  // namespace

// `report --traces` writes its flights' traces itself (from the flights it keeps in memory):
// they carry the same `#` lines, so each replays from the file alone too.
TEST(TraceReplay, EveryTraceOfReportReplaysFromItself) {
  ladrc::testing::TempDir dir;
  const std::string out = (dir.path() / "report").string();
  ASSERT_EQ(ladrc::testing::run_cli("report --gnuplot /nonexistent/gnuplot --quiet --traces --out " + out).exit_code,
            0);
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out + "/traces")) {
    const Csv csv = parse_csv(ladrc::testing::read_text(entry.path().string()));
    ASSERT_FALSE(csv.parameters.empty()) << entry.path() << " has no # lines";
    EXPECT_LT(worst_relative_replay_error(csv, entry.path().filename().string()), kReplayTolerance) << entry.path();
    ++replayed;
  }
  EXPECT_GE(replayed, 8);
}
