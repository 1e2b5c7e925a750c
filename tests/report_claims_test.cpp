// The measurements behind the report's claims table, on series whose answers are known.

#include "report/report_claims.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace ladrc::report;

std::vector<double> times(int n, double ts) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = i * ts;
  return t;
}

TEST(ReportClaims, RecoveryIsLastSampleAboveThresholdPlusOnePeriod) {
  const std::vector<double> t = times(100, 0.1);  // 0 .. 9.9 s
  std::vector<double> e(100, 0.0);
  e[30] = 0.5;   // 3.0 s: the peak
  e[45] = -0.2;  // 4.5 s: last excursion beyond 0.1
  e[50] = 0.05;  // inside the band
  const RecoveryFigure r = recovery_after(t, e, 2.0, 0.1);
  EXPECT_TRUE(r.recovered);
  EXPECT_NEAR(r.time, 4.5 + 0.1 - 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.peak, 0.5);
  EXPECT_NEAR(r.peak_time, 3.0, 1e-12);
}

TEST(ReportClaims, RecoveryIsZeroWhenNeverAboveAndNeverWhenEndingAbove) {
  const std::vector<double> t = times(10, 1.0);
  EXPECT_DOUBLE_EQ(recovery_after(t, std::vector<double>(10, 0.01), 0.0, 0.1).time, 0.0);
  std::vector<double> e(10, 0.0);
  e.back() = 1.0;
  const RecoveryFigure r = recovery_after(t, e, 0.0, 0.1);
  EXPECT_FALSE(r.recovered);
  EXPECT_TRUE(std::isnan(r.time));
  EXPECT_THROW(recovery_after(t, e, 20.0, 0.1), std::invalid_argument);
  EXPECT_THROW(recovery_after(t, std::vector<double>(3), 0.0, 0.1), std::invalid_argument);
}

TEST(ReportClaims, QuietErrorCountsOnlyAfterTheReferenceHeldStill) {
  const std::vector<double> t = times(60, 0.1);  // 6 s
  std::vector<double> ref(60, 0.0), y(60, 0.0);
  for (int i = 20; i < 60; ++i) ref[i] = 1.0;            // own step at 2 s
  y[25] = 0.7;                                           // 2.5 s: own transient, 0.5 s after the step
  y[50] = 0.9;                                           // 5.0 s: error 0.1, 3 s after the step
  EXPECT_NEAR(quiet_error(t, ref, y, 2.0), 1.0, 1e-12);  // y = 0 at [4, 6) except 5.0 s: error 1
  std::vector<double> tracking(60, 0.0);
  for (int i = 20; i < 60; ++i) tracking[i] = 1.0;
  tracking[25] = 0.3;  // large error inside the guard: ignored
  tracking[50] = 0.9;  // error 0.1 after the guard: counted
  EXPECT_NEAR(quiet_error(t, ref, tracking, 2.0), 0.1, 1e-12);
}

TEST(ReportClaims, WindowsDifferencesAndRms) {
  const std::vector<double> t = times(5, 1.0);
  const std::vector<double> v = {1, -3, 2, 5, -1};
  EXPECT_DOUBLE_EQ(max_abs_in_window(t, v, 1.0, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(max_abs_difference({1, 2, 3}, {1, 2.5, 2}), 1.0);
  EXPECT_NEAR(rms_from(t, v, 3.0), std::sqrt((25.0 + 1.0) / 2.0), 1e-12);
  const auto d = distance_series({3}, {0}, {0}, {0}, {4}, {0});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_DOUBLE_EQ(d[0], 5.0);
}

TEST(ReportClaims, VerdictRulesFollowTheirStatement) {
  EXPECT_EQ(at_most(1.9, 2.0, 1.0), Verdict::kReproduced);
  EXPECT_EQ(at_most(2.5, 2.0, 1.0), Verdict::kPartly);
  EXPECT_EQ(at_most(3.5, 2.0, 1.0), Verdict::kNotReproduced);
  EXPECT_EQ(at_most(NAN, 2.0, 1.0), Verdict::kNotReproduced);
  EXPECT_EQ(matches_or_below(11.5, 10.02, 2.0), Verdict::kReproduced);
  EXPECT_EQ(matches_or_below(1.4, 7.56, 2.0), Verdict::kPartly);
  EXPECT_EQ(matches_or_below(22.3, 7.48, 2.0), Verdict::kNotReproduced);
}

TEST(ReportClaims, TwoConditionVerdictIsPartlyWhenOnlyOneHolds) {
  EXPECT_EQ(both_or_one(true, true), Verdict::kReproduced);
  EXPECT_EQ(both_or_one(true, false), Verdict::kPartly);
  EXPECT_EQ(both_or_one(false, true), Verdict::kPartly);
  EXPECT_EQ(both_or_one(false, false), Verdict::kNotReproduced);
}

TEST(ReportClaims, TablesEscapeSeparators) {
  ClaimRow r;
  r.figure = "Fig. 1";
  r.claim = "a | b";
  r.note = "x, \"y\"";
  r.verdict = Verdict::kPartly;
  const std::string md = claims_markdown({r});
  EXPECT_NE(md.find("a \\| b"), std::string::npos) << md;
  EXPECT_NE(md.find("**partly**"), std::string::npos);
  const std::string csv = claims_csv({r});
  EXPECT_NE(csv.find("\"x, \"\"y\"\"\""), std::string::npos) << csv;
}

}  // namespace
