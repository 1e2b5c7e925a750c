# The paper's section-4 experiments flown again on a gain set: their flights, figures and
# the verdict on each claim (docs/reproduction.md). Never depends on distributed/.
ladrc_library(report
  SOURCES
  report_claims.cpp
  report_history.cpp
  report_plot.cpp
  report_flight.cpp
  report_experiment_table.cpp
  report_flight_book.cpp
  report_figure_kit.cpp
  report_total_disturbance.cpp
  report_fig06_yaw_optimisation.cpp
  report_fig07_attitude_steps.cpp
  report_fig08_hover_noise.cpp
  report_fig09_disturbance.cpp
  report_fig10_parameter_robustness.cpp
  report_fig11_rotor_fault.cpp
  report_fig12_ellipse_fault.cpp
  report_fig13_control_inputs.cpp
  report_experiments.cpp
  LINKS ladrc::config ladrc::output ladrc::objectives ladrc::simulation)
