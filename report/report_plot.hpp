#pragma once
// Figures of `ladrc-tune report` as data, and their gnuplot rendering: a figure is a grid of
// panels, a panel a set of (x, y) series with a style. The writer turns one figure into a
// data file (one gnuplot `index` block per series) and a script that draws a PNG with the
// pngcairo terminal; the runner calls gnuplot and renames the PNG into place only when
// gnuplot succeeded, so a failed plot never leaves a half-drawn picture.

#include <string>
#include <vector>

namespace ladrc::report {

// Colour and line of a series. References are dashed (the issue: "references dashed").
struct SeriesStyle {
  std::string colour = "#1f4e9c";  // gnuplot rgb
  int dash = 1;                    // gnuplot dash type: 1 solid, 2 dashed, 3 dotted
  double width = 1.6;
};

struct Series {
  std::string title;  // legend entry; empty: no legend entry
  std::vector<double> x, y;
  SeriesStyle style;
};

// Every field has a default ({} for the empty ones), so that a designated initializer names
// only what it sets.
struct Panel {
  std::string title{};
  std::string xlabel{}, ylabel{};  // with units, e.g. "t [s]", "ψ [rad]"
  std::vector<Series> series{};
  // Grid cell and span; panels with span > 1 are drawn across columns.
  int row = 0, column = 0, column_span = 1;
  bool equal_axes = false;  // x and y on the same scale (a flight path)
  bool log_y = false;
  double xmin = 0.0, xmax = 0.0;           // xmin < xmax: fixed x range, else autoscale
  double ymin = 0.0, ymax = 0.0;           // ymin < ymax: fixed y range
  std::string key = "top right";           // gnuplot `set key` position
  std::vector<double> vertical_markers{};  // dashed grey lines at these x (a fault, a deadline)
};

struct Figure {
  std::string stem{};   // file name without extension: fig07_attitude_steps
  std::string title{};  // above the panels
  int rows = 1, columns = 1;
  int width = 1100, height = 700;  // pixels
  std::vector<Panel> panels{};
};

// The data file: every series of every panel as an index block "x y" (6 significant digits:
// enough for a picture; the claims are computed from the full-precision flights).
std::string figure_data(const Figure& f);
// The gnuplot script that reads `data_file` and writes `png_file` (paths as gnuplot sees
// them from the directory it runs in).
std::string figure_script(const Figure& f, const std::string& data_file, const std::string& png_file);

}  // namespace ladrc::report
