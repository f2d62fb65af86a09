# swarm_calibrate: odometry calibration from trial logs (`swarm-gs calibrate`).
add_library(swarm_calibrate calibrate.cpp calibrate_command.cpp batch_log.cpp)
target_compile_options(swarm_calibrate PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_calibrate PUBLIC swarm_log swarm_analysis robot_agent_core swarm_subcommand PRIVATE CLI11::CLI11)

swarm_add_test(calibrate_test
  SOURCES calibrate_test.cpp
  LIBS swarm_calibrate swarm_spec
  LABELS ground_station
)

# The measured effect of calibration (experiments/README.md "Odometry calibration").
add_executable(swarm-calibration-study calibration_study_main.cpp)
target_compile_options(swarm-calibration-study PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm-calibration-study PRIVATE swarm_calibrate swarm_spec swarm_report swarm::opencv CLI11::CLI11)
