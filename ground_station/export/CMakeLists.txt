# ground_station/export: `swarm-gs export LOG --mcap OUT` (README.md "Looking
# at a trial elsewhere"). The MCAP itself is written by the Node tool in
# tools/mcap_export (official @mcap/core); this library prepares its inputs.
add_library(swarm_export STATIC export_inputs.cpp export_command.cpp)
target_compile_options(swarm_export PRIVATE ${SWARM_WARNINGS})
target_include_directories(swarm_export PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(swarm_export PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(swarm_export
  PUBLIC swarm_log swarm_analysis swarm_subcommand
  PRIVATE swarm_orchestrator swarm_json swarm_common CLI11::CLI11 SQLite::SQLite3)

# The export test: a short simulated trial's log (dashboard_testlog --source
# sim), exported by swarm-gs and read back with @mcap/core in Node
# (tools/mcap_export/test/). Skipped when node or the npm packages are missing.
if(SWARM_BUILD_TESTS)
  add_test(NAME McapExport.ReadBackWithTheMcapLibrary
           COMMAND ${PROJECT_SOURCE_DIR}/tools/mcap_export/test/run_export_test.sh
                   $<TARGET_FILE:swarm-gs> $<TARGET_FILE:dashboard_testlog>)
  set_tests_properties(McapExport.ReadBackWithTheMcapLibrary PROPERTIES
    LABELS "ground_station;export" TIMEOUT 180 SKIP_RETURN_CODE 77)
endif()

swarm_add_test(export_test
  SOURCES export_inputs_test.cpp
  LIBS swarm_export swarm_dashboard_synthetic_log swarm_log
  LABELS export
)
