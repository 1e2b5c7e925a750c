# The command line: main and one file per subcommand; everything they run is in the
# libraries beside this folder.
add_executable(ladrc-tune
  main.cpp
  tune_command.cpp
  simulate_command.cpp
  compare_command.cpp
  optimize_command.cpp
  report_command.cpp)
target_link_libraries(ladrc-tune PRIVATE ladrc::cluster ladrc::tuning ladrc::report ladrc::compare ladrc::output
                                         ladrc::config ladrc::objectives ladrc::simulation ladrc::optimizer
                                         CLI11::CLI11)
target_compile_definitions(ladrc-tune PRIVATE LADRC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ladrc_target_defaults(ladrc-tune)
