# The paper's section-4 experiments flown again on a gain set: their flights, figures and
# the verdict on each claim (docs/reproduction.md). Never depends on distributed/.
ladrc_library(report
  SOURCES
  report_claims.cpp
  report_history.cpp
  report_plot.cpp
  report_flight.cpp
  report_experiments.cpp
  LINKS ladrc::config ladrc::output ladrc::objectives ladrc::simulation)
