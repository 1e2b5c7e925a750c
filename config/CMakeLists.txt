# The only code that parses input JSON: jobs, scenarios and gains files, with every problem
# named by file and JSON pointer (InputError, exit code 2). It also holds the job model
# (config/job.hpp) that the tuner takes, and the shipped configs compiled into the binary.
ladrc_library(config
  SOURCES
  input_file.cpp
  json_reader.cpp
  scenario_loader.cpp
  gains_file.cpp
  job_files.cpp
  overrides_loader.cpp
  stage_scenarios_loader.cpp
  stage_loader.cpp
  validation_loader.cpp
  job_loader.cpp
  plant_keys.cpp
  airframe_file.cpp
  plant_overrides.cpp
  airframe_mismatch.cpp
  flown_sample_time.cpp
  header_namespace.cpp
  LINKS ladrc::objectives ladrc::simulation ladrc::optimizer ladrc::plant ladrc::control
        nlohmann_json::nlohmann_json)
target_include_directories(ladrc_config PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
include(${PROJECT_SOURCE_DIR}/cmake/LadrcEmbed.cmake)
ladrc_embed_text(ladrc_config hand_picked_gains ${PROJECT_SOURCE_DIR}/configs/gains/hand_picked.json)
# The default job and the scenarios and airframes it may name, so `ladrc-tune tune` runs from
# anywhere.
ladrc_embed_files(ladrc_config config_files ${PROJECT_SOURCE_DIR}/configs
                  ${PROJECT_SOURCE_DIR}/configs/paper.json ${PROJECT_SOURCE_DIR}/configs/scenarios/*.json
                  ${PROJECT_SOURCE_DIR}/configs/airframes/*.json)
