# ground_station: swarm-gs (trial specs, orchestration, SQLite recorder) plus the
# analysis, report and dashboard libraries in their own folders. See README.md.

# --- the trial log: SQLite writer and reader ---------------------------------
# schema.sql is the documented schema; it is compiled in as a string.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/log/schema.sql SWARM_LOG_SCHEMA_SQL)
configure_file(log/schema_sql.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/log/schema_sql.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS log/schema.sql)

add_subdirectory(subcommand)  # the interface of swarm-gs's subcommands
add_subdirectory(report)
add_subdirectory(dashboard)

add_library(swarm_log
  log/sqlite_db.cpp
  log/log_writer.cpp
  log/log_tables.cpp
  log/log_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/log/schema_sql.cpp
)
target_compile_options(swarm_log PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_log PUBLIC swarm_spec SQLite::SQLite3 Threads::Threads PRIVATE swarm_common spdlog::spdlog)

# --- the recorder: every topic from DDS into the log -----------------------------
add_library(swarm_recorder recorder/recorder.cpp recorder/event_ledger.cpp)
target_compile_options(swarm_recorder PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_recorder PUBLIC swarm_log swarm_dds)

# --- orchestration of a trial, and log -> report ------------------------------------
add_library(swarm_orchestrator
  orchestrator/agent_directory.cpp
  orchestrator/live_monitor.cpp
  orchestrator/sim_process.cpp
  orchestrator/report_runner.cpp
  orchestrator/resume_state.cpp
  orchestrator/stand_in.cpp
  orchestrator/trial_runner.cpp
  cli/json_lines.cpp
)
target_compile_options(swarm_orchestrator PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_orchestrator PUBLIC swarm_recorder swarm_analysis swarm_report swarm_sim swarm_controller swarm_common swarm_keys PRIVATE spdlog::spdlog)

add_subdirectory(calibrate)  # `swarm-gs calibrate`: odometry calibration from logs
add_subdirectory(keys)       # `swarm-gs keys`: DDS Security keys of a lab
add_subdirectory(export)     # `swarm-gs export`: a log as MCAP
add_subdirectory(sweep)      # `swarm-gs sweep`: parameter sweeps (experiments/)

add_executable(swarm-gs cli/swarm_gs_main.cpp cli/record_command.cpp)
target_compile_options(swarm-gs PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm-gs PRIVATE swarm_orchestrator swarm_common swarm_dds_cli swarm_subcommand swarm_dashboard
                      swarm_calibrate swarm_keys swarm_export swarm_sweep)

# --- tests ---------------------------------------------------------------------
# DDS tests use domains 80-99 and 120-123, one per test.
swarm_add_test(ground_station_test
  SOURCES
    log/log_writer_test.cpp
    log/log_reader_test.cpp
    recorder/recorder_test.cpp
    recorder/event_ledger_test.cpp
    orchestrator/agent_directory_test.cpp
    orchestrator/live_monitor_test.cpp
    orchestrator/resume_state_test.cpp
    orchestrator/sim_process_test.cpp
    orchestrator/stand_in_test.cpp
    orchestrator/trial_runner_test.cpp
    orchestrator/secured_trial_test.cpp
    orchestrator/silence_watch_test.cpp
    cli/json_lines_test.cpp
    cli/swarm_gs_test.cpp
  LIBS swarm_spec swarm_log swarm_recorder swarm_orchestrator swarm_common swarm_dds_cli
  LABELS ground_station
)
if(SWARM_BUILD_TESTS)
  target_compile_definitions(ground_station_test PRIVATE
    SWARM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/.."
    SWARM_GS_EXE="$<TARGET_FILE:swarm-gs>"
    SWARM_FAKE_AGENTS_EXE="$<TARGET_FILE:gs_fake_agents>")
  add_dependencies(ground_station_test swarm-gs gs_fake_agents keys_test_peer)
  # Outsider participants of the secured-trial tests (keys/keys_test_peer.cpp).
  target_compile_definitions(ground_station_test PRIVATE SWARM_KEYS_PEER_EXE="$<TARGET_FILE:keys_test_peer>")
  # End-to-end with the real simulator, and robot_agent --body sim bodies
  # standing in for real robots (orchestrator/stand_in_test.cpp).
  target_compile_definitions(ground_station_test PRIVATE SWARM_SIM_AGENTS_EXE="$<TARGET_FILE:sim_agents>"
                             ROBOT_AGENT_EXE="$<TARGET_FILE:robot_agent>")
  add_dependencies(ground_station_test sim_agents robot_agent)
  # A scripted stand-in for sim_agents (real DDS, fake world) for the
  # orchestration tests.
  add_executable(gs_fake_agents orchestrator/fake_agents_main.cpp)
  target_compile_options(gs_fake_agents PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(gs_fake_agents PRIVATE swarm_spec swarm_dds swarm_dds_cli swarm_common)
endif()
