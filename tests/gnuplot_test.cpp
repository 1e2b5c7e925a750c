// Starting gnuplot: a missing one is reported, not thrown, and leaves no picture behind.

#include "output/gnuplot.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.hpp"

namespace {

using namespace ladrc::output;

TEST(Gnuplot, MissingGnuplotIsReportedNotThrown) {
  ladrc::testing::TempDir dir;
  EXPECT_FALSE(gnuplot_available("/nonexistent/gnuplot", nullptr));
  const PlotRun run = run_gnuplot("/nonexistent/gnuplot", dir.path().string(), "fig.gp", "fig.png", "fig.log");
  EXPECT_FALSE(run.drawn);
  EXPECT_NE(run.message.find("could not be started"), std::string::npos) << run.message;
  EXPECT_FALSE(std::filesystem::exists(dir.file("fig.png")));
}

}  // namespace
