// Reading the tuning history.csv that `tune` writes, for the report's Fig. 6.

#include "report/report_history.hpp"

#include <gtest/gtest.h>

#include "config/input_error.hpp"

namespace {

using ladrc::config::InputError;
using ladrc::report::parse_history_csv;

TEST(ReportHistory, ReadsTheRowsTuneWrites) {
  const auto rows = parse_history_csv(
      "stage,iteration,evaluations,best,mean,wall_seconds\nyaw,0,100,0.5,1e6,0.1\nyaw,1,200,0.25,3.5,0.2\n", "h.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].stage, "yaw");
  EXPECT_EQ(rows[1].iteration, 1);
  EXPECT_EQ(rows[1].evaluations, 200);
  EXPECT_DOUBLE_EQ(rows[1].best, 0.25);
  EXPECT_DOUBLE_EQ(rows[0].mean, 1e6);
}

TEST(ReportHistory, WrongHeaderOrFieldNamesTheFileAndLine) {
  try {
    parse_history_csv("t,psi\n", "h.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("h.csv:1: header"), std::string::npos) << e.what();
  }
  try {
    parse_history_csv("stage,iteration,evaluations,best,mean,wall_seconds\nyaw,0,100,abc,1,0\n", "h.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("h.csv:2: best"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_history_csv("stage,iteration,evaluations,best,mean,wall_seconds\nyaw,0\n", "h.csv"), InputError);
}

}  // namespace
