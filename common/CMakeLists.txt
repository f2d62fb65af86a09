# swarm_common: small runtime helpers shared by the executables (logging set-up,
# the DDS command-line flags, clean shutdown on signals, clocks). See README.md.
add_library(swarm_common STATIC logging.cpp dds_cli.cpp signals.cpp)
target_compile_options(swarm_common PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_common PUBLIC swarm_dds spdlog::spdlog CLI11::CLI11)

swarm_add_test(swarm_common_test
  SOURCES logging_test.cpp dds_cli_test.cpp signals_test.cpp clock_test.cpp
  LIBS swarm_common
  LABELS common)
