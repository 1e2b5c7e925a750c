#include "report/report_figure_kit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ladrc::report {

namespace {

std::size_t index(Variant v) { return static_cast<std::size_t>(v); }

// Indexed by Variant.
constexpr const char* kVariantColours[] = {colour::kBlue, colour::kGreen, colour::kRed};
constexpr const char* kVariantLabels[] = {"LADRC + TDC", "LADRC (no TDC)", "PID"};
constexpr std::string ClaimRow::*kOurs[] = {&ClaimRow::ladrc_tdc, &ClaimRow::ladrc, &ClaimRow::pid};

}  // namespace

const char* variant_colour(Variant v) { return kVariantColours[index(v)]; }
const char* variant_label(Variant v) { return kVariantLabels[index(v)]; }

Series line(const std::string& title, std::vector<double> x, std::vector<double> y, const std::string& colour, int dash,
            double width) {
  Series s;
  s.title = title;
  s.x = std::move(x);
  s.y = std::move(y);
  s.style.colour = colour;
  s.style.dash = dash;
  s.style.width = width;
  return s;
}

Series reference(const std::string& title, std::vector<double> x, std::vector<double> y, const std::string& colour) {
  return line(title, std::move(x), std::move(y), colour, 2, 1.3);
}

Series hline(const std::string& title, double x0, double x1, double y, const std::string& colour) {
  return line(title, {x0, x1}, {y, y}, colour, 3, 1.2);
}

Panel attitude_panel(const Flight& f, const std::string& title, bool legend_refs, bool with_setpoints) {
  Panel p{.title = title, .xlabel = "t [s]", .ylabel = "attitude [rad]", .key = "top left"};
  const char* names[3] = {"phi", "theta", "psi"};
  const char* labels[3] = {"roll φ", "pitch θ", "yaw ψ"};
  const std::vector<double> t = f.column("t");
  for (int k = 0; k < 3; ++k) {
    if (with_setpoints) {
      p.series.push_back(reference(legend_refs ? std::string(labels[k]) + " reference" : "", t,
                                   f.column(std::string(names[k]) + "_ref"), colour::kAxis[k]));
    }
    p.series.push_back(line(labels[k], t, f.column(names[k]), colour::kAxis[k]));
  }
  return p;
}

Panel position_panel(const Flight& f, const std::string& title, double t0) {
  Panel p{.title = title, .xlabel = "t [s]", .ylabel = "position [m]", .key = "bottom right"};
  const char* names[3] = {"x", "y", "z"};
  const std::vector<double> t = f.column("t");
  for (int k = 0; k < 3; ++k) {
    p.series.push_back(reference("", t, f.column(std::string(names[k]) + "_ref"), colour::kAxis[k]));
    p.series.push_back(line(names[k], t, f.column(names[k]), colour::kAxis[k]));
  }
  if (t0 > 0.0) p.xmin = t0, p.xmax = t.empty() ? t0 + 1 : t.back();
  return p;
}

std::vector<double> minus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(std::min(a.size(), b.size()));
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

std::vector<double> scaled(std::vector<double> v, double k) {
  for (double& x : v) x *= k;
  return v;
}

const simulation::ChannelMetrics& channel(const Flight& f, simulation::Channel c) {
  return f.metrics.channels[static_cast<int>(c)];
}

double total_iae(const Flight& f) {
  double sum = 0.0;
  for (const simulation::ChannelMetrics& c : f.metrics.channels) {
    if (c.tracked) sum += c.iae;
  }
  return sum;
}

std::vector<double> position_error(const Flight& f) {
  return distance_series(f.column("x_ref"), f.column("y_ref"), f.column("z_ref"), f.column("x"), f.column("y"),
                         f.column("z"));
}

std::vector<double> fault_deviation(const Flight& faulty, const Flight& healthy) {
  return distance_series(faulty.column("x"), faulty.column("y"), faulty.column("z"), healthy.column("x"),
                         healthy.column("y"), healthy.column("z"));
}

std::string pct(double v) { return cell(v, 3) + " %"; }
std::string mm(double metres) { return cell(1000.0 * metres, 3) + " mm"; }
std::string seconds(double v) { return std::isfinite(v) ? cell(v, 3) + " s" : std::string("never"); }

std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream out;
  out << "|";
  for (const std::string& h : header) out << " " << h << " |";
  out << "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) out << (i == 0 ? " --- |" : " ---: |");
  out << "\n";
  for (const auto& r : rows) {
    out << "|";
    for (const std::string& c : r) out << " " << c << " |";
    out << "\n";
  }
  return out.str();
}

std::string commands_block(const FlightBook& book, const std::vector<FlightKey>& keys, const std::string& gains) {
  std::string out = "Reproduce any curve with `simulate --trace` (same numbers):\n\n";
  for (const FlightKey& k : keys) out += "    " + simulate_command_for(book.get(k).spec, gains) + "\n";
  return out + "\n";
}

std::string commands_block(const FlightBook& book, Experiment e, const std::string& gains) {
  std::vector<FlightKey> keys;
  for (Variant v : kVariants) keys.push_back({e, v});
  return commands_block(book, keys, gains);
}

std::string& ours(ClaimRow& row, Variant v) { return row.*kOurs[index(v)]; }

}  // namespace ladrc::report
