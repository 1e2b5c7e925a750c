#pragma once
// What the eight figure files (report/report_fig06_*.cpp .. report_fig13_*.cpp) share: the
// figure functions themselves, the colours and legends of the variants, the series and
// panels several figures draw, the arithmetic on flights, and the words and tables of the
// text under a figure. A figure file holds only what is its own: its panels, its numbers,
// its text and its claims.

#include <array>
#include <string>
#include <vector>

#include "report/report_claims.hpp"
#include "report/report_experiment_table.hpp"
#include "report/report_experiments.hpp"
#include "report/report_flight_book.hpp"
#include "report/report_plot.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::report {

// What a figure file makes of the flights: the panels (report/report_experiments.cpp frames
// them with the figure's stem, title and grid), the text under the figure, and the claims
// its flights decide.
struct FigureContent {
  std::vector<Panel> panels;
  std::string markdown;  // caption, the numbers of the figure, the commands
  std::vector<ClaimRow> claims;
};

// The paper's Figures 6-13, one file each.
FigureContent figure06_yaw_optimisation(const FlightBook& book, const ReportInputs& in);
FigureContent figure07_attitude_steps(const FlightBook& book, const ReportInputs& in);
FigureContent figure08_hover_noise(const FlightBook& book, const ReportInputs& in);
FigureContent figure09_disturbance(const FlightBook& book, const ReportInputs& in);
FigureContent figure10_parameter_robustness(const FlightBook& book, const ReportInputs& in);
FigureContent figure11_rotor_fault(const FlightBook& book, const ReportInputs& in);
FigureContent figure12_ellipse_fault(const FlightBook& book, const ReportInputs& in);
FigureContent figure13_control_inputs(const FlightBook& book, const ReportInputs& in);

// ---- Layout ---------------------------------------------------------------------------

// Colours: one per controller (LADRC + TDC blue as the paper's Fig. 12, without TDC green,
// PID red), one per axis in multi-axis panels; references in the axis colour, dashed.
namespace colour {
inline constexpr const char* kBlue = "#1f4e9c";
inline constexpr const char* kGreen = "#2e8b57";
inline constexpr const char* kRed = "#c0392b";
inline constexpr const char* kOrange = "#e08a00";
inline constexpr const char* kBlack = "#000000";
inline constexpr const char* kGrey = "#707070";
inline constexpr const char* kAxis[3] = {"#1f77b4", "#d62728", "#2ca02c"};
}  // namespace colour

const char* variant_colour(Variant v);
const char* variant_label(Variant v);  // legends and table rows: "LADRC + TDC"
// Curves of all three variants are drawn in this order, so the paper's controller is on top.
inline constexpr std::array<Variant, 3> kDrawOrder = {Variant::kPid, Variant::kLadrc, Variant::kLadrcTdc};

Series line(const std::string& title, std::vector<double> x, std::vector<double> y, const std::string& colour,
            int dash = 1, double width = 1.6);
// Dashed: the "references dashed".
Series reference(const std::string& title, std::vector<double> x, std::vector<double> y,
                 const std::string& colour = colour::kBlack);
// Dotted horizontal line from x0 to x1 (a bound).
Series hline(const std::string& title, double x0, double x1, double y, const std::string& colour = colour::kGrey);

// Roll, pitch and yaw of a flight, with their references dashed when `with_setpoints`.
Panel attitude_panel(const Flight& f, const std::string& title, bool legend_refs, bool with_setpoints = true);
// x, y and z of a flight with their references dashed; from t0 to the end when t0 > 0.
Panel position_panel(const Flight& f, const std::string& title, double t0 = 0.0);

// ---- Arithmetic on flights -----------------------------------------------------------

std::vector<double> minus(const std::vector<double>& a, const std::vector<double>& b);  // over the common length
std::vector<double> scaled(std::vector<double> v, double k);
const simulation::ChannelMetrics& channel(const Flight& f, simulation::Channel c);
// The IAE summed over the channels the scenario tracks.
double total_iae(const Flight& f);
// |r - p| of the true position, x, y, z.
std::vector<double> position_error(const Flight& f);
// |p_faulty - p_healthy|: what the fault alone did, the noise being the same in both.
std::vector<double> fault_deviation(const Flight& faulty, const Flight& healthy);

// ---- Text -----------------------------------------------------------------------------

std::string pct(double v);      // "1.95 %"
std::string mm(double metres);  // "13.8 mm"
std::string seconds(double v);  // "0.97 s", "never" when not finite
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
// "Reproduce any curve with `simulate --trace`", one command per flight.
std::string commands_block(const FlightBook& book, const std::vector<FlightKey>& keys, const std::string& gains);
// The same for the three variants of an experiment, in the table's order.
std::string commands_block(const FlightBook& book, Experiment e, const std::string& gains);

// The claim row's "ours" column of a variant.
std::string& ours(ClaimRow& row, Variant v);
// The row with its three "ours" columns filled with text(variant).
template <typename Text>
ClaimRow with_ours(ClaimRow row, Text text) {
  for (Variant v : kVariants) ours(row, v) = text(v);
  return row;
}

}  // namespace ladrc::report
