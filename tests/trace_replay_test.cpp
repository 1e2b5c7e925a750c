// The trace of `simulate` replayed through an independent RK4 of DESIGN.md section 2's
// equations, written here from the design rather than from plant/: every state of every
// row must follow from the previous row's state, rotor speeds and effectiveness.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace {

using State = std::array<double, 12>;

struct Table1 {
  double m = 1.731, g = 9.7913, l = 0.225, b = 1.0792e-5, d = 1.8992e-7;
  double jx = 9.5065e-3, jy = 1.0e-2, jz = 1.6580e-2, jr = 6.0e-5, ts = 0.01;
};

State rhs(const Table1& p, const State& x, const double w[4], const double alpha[4]) {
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
  f[1] = (p.jy - p.jz) / p.jx * dtheta * dpsi + p.jr / p.jx * omega * dtheta + u2 / p.jx;
  f[2] = dtheta;
  f[3] = (p.jz - p.jx) / p.jy * dphi * dpsi - p.jr / p.jy * omega * dphi + u3 / p.jy;
  f[4] = dpsi;
  f[5] = (p.jx - p.jy) / p.jz * dphi * dtheta + u4 / p.jz;
  f[6] = x[7];
  f[7] = (std::cos(phi) * std::sin(theta) * std::cos(psi) + std::sin(phi) * std::sin(psi)) * u1 / p.m;
  f[8] = x[9];
  f[9] = (std::cos(phi) * std::sin(theta) * std::sin(psi) - std::sin(phi) * std::cos(psi)) * u1 / p.m;
  f[10] = x[11];
  f[11] = std::cos(phi) * std::cos(theta) * u1 / p.m - p.g;
  return f;
}

State rk4(const Table1& p, const State& x, const double w[4], const double alpha[4]) {
  auto add = [](const State& a, const State& k, double h) {
    State r;
    for (int i = 0; i < 12; ++i) r[i] = a[i] + h * k[i];
    return r;
  };
  const double h = p.ts;
  const State k1 = rhs(p, x, w, alpha);
  const State k2 = rhs(p, add(x, k1, h / 2), w, alpha);
  const State k3 = rhs(p, add(x, k2, h / 2), w, alpha);
  const State k4 = rhs(p, add(x, k3, h), w, alpha);
  State next;
  for (int i = 0; i < 12; ++i) next[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return next;
}

struct Csv {
  std::map<std::string, int> column;
  std::vector<std::vector<double>> rows;
};

Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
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

void expect_trace_replays(const std::string& scenario, const std::string& controller) {
  ladrc::testing::TempDir dir;
  const std::string trace = dir.file("trace.csv");
  const auto result = ladrc::testing::run_cli("simulate " + ladrc::testing::source_path(scenario) + " --controller " +
                                              controller + " --quiet --trace " + trace);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Csv csv = parse_csv(ladrc::testing::read_text(trace));
  ASSERT_GT(csv.rows.size(), 100u);
  const char* states[12] = {"phi", "dphi", "theta", "dtheta", "psi", "dpsi", "x", "dx", "y", "dy", "z", "dz"};
  for (const char* required : {"t", "w1", "w4", "alpha1", "alpha4", "x_ref", "psi_ref", "vx_ref", "theta_ref",
                               "phi_meas", "z_meas", "U1", "U4"}) {
    ASSERT_TRUE(csv.column.count(required)) << "trace lacks column " << required;
  }
  EXPECT_EQ(csv.rows.front()[csv.column.at("t")], 0.0);
  const Table1 p;
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < csv.rows.size(); ++k) {
    const auto& row = csv.rows[k];
    State x;
    for (int i = 0; i < 12; ++i) x[i] = row[csv.column.at(states[i])];
    double w[4], alpha[4];
    for (int i = 0; i < 4; ++i) {
      w[i] = row[csv.column.at("w" + std::to_string(i + 1))];
      alpha[i] = row[csv.column.at("alpha" + std::to_string(i + 1))];
    }
    const State next = rk4(p, x, w, alpha);
    for (int i = 0; i < 12; ++i) worst = std::max(worst, std::abs(next[i] - csv.rows[k + 1][csv.column.at(states[i])]));
  }
  // Same algorithm, same inputs: agreement is at rounding level, far inside the 1e-6 the
  // design asks for.
  EXPECT_LT(worst, 1e-9) << scenario;
}

TEST(TraceReplay, AttitudeStepsTraceFollowsAnIndependentRk4) {
  expect_trace_replays("configs/scenarios/paper_attitude_steps.json", "ladrc");
}

TEST(TraceReplay, HoverWithNoiseTraceFollowsAnIndependentRk4) {
  expect_trace_replays("configs/scenarios/paper_hover_noise.json", "ladrc");
}

TEST(TraceReplay, PidTraceFollowsAnIndependentRk4) {
  expect_trace_replays("configs/scenarios/paper_hover_noise.json", "pid");
}

TEST(TraceReplay, RotorFaultTraceRecordsTheEffectivenessInForce) {
  ladrc::testing::TempDir dir;
  const std::string trace = dir.file("trace.csv");
  ASSERT_EQ(
      ladrc::testing::run_cli("simulate " + ladrc::testing::source_path("configs/scenarios/paper_rotor_fault.json") +
                              " --quiet --trace " + trace)
          .exit_code,
      0);
  const Csv csv = parse_csv(ladrc::testing::read_text(trace));
  const int t = csv.column.at("t"), a1 = csv.column.at("alpha1"), a2 = csv.column.at("alpha2");
  for (const auto& row : csv.rows) {
    EXPECT_EQ(row[a1], row[t] < 20.0 - 1e-9 ? 1.0 : 0.8) << "t = " << row[t];
    EXPECT_EQ(row[a2], 1.0);
  }
}

}  // namespace
