// The gnuplot writer: data blocks line up with the plot clauses, references are dashed and
// labels are quoted safely (starting gnuplot: gnuplot_test.cpp).

#include "report/report_plot.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace {

using namespace ladrc::report;

Figure two_series() {
  Figure f;
  f.stem = "fig";
  f.title = "a \"quoted\" title";
  Panel p;
  p.title = "ψ'' and back\\slash";
  p.xlabel = "t [s]";
  p.ylabel = "ψ [rad]";
  Series ref;
  ref.title = "reference";
  ref.x = {0, 1};
  ref.y = {1, 1};
  ref.style.dash = 2;
  Series y;
  y.title = "response";
  y.x = {0, 1};
  y.y = {0, 0.9};
  Series empty;  // no points: must not produce an index gnuplot cannot find
  empty.title = "nothing";
  p.series = {ref, empty, y};
  f.panels = {p};
  return f;
}

TEST(ReportPlot, DataHasOneIndexBlockPerDrawableSeries) {
  const std::string data = figure_data(two_series());
  EXPECT_NE(data.find("# index 0: "), std::string::npos);
  EXPECT_NE(data.find("# index 1: "), std::string::npos);
  EXPECT_EQ(data.find("# index 2: "), std::string::npos);
  EXPECT_NE(data.find("1 0.9\n"), std::string::npos) << data;
}

TEST(ReportPlot, ScriptDrawsReferencesDashedAndEscapesLabels) {
  const std::string script = figure_script(two_series(), "fig.dat", "fig.png.tmp");
  EXPECT_NE(script.find("set terminal pngcairo"), std::string::npos);
  EXPECT_NE(script.find("index 0 using 1:2 with lines lw 1.6 dt 2"), std::string::npos) << script;
  EXPECT_NE(script.find("index 1 using 1:2 with lines lw 1.6 dt 1"), std::string::npos) << script;
  EXPECT_NE(script.find("a \\\"quoted\\\" title"), std::string::npos) << script;
  EXPECT_NE(script.find("back\\\\slash"), std::string::npos) << script;
  EXPECT_NE(script.find("set xlabel \"t [s]\""), std::string::npos);
}

}  // namespace
