# ground_station: swarm-gs (trial specs, orchestration, SQLite recorder) plus the
# analysis, report and dashboard libraries in their own folders. See README.md.

# --- trial spec loader (also linked by sim_agents) -------------------------
add_library(swarm_spec
  spec/yaml_map.cpp
  spec/spec_loader.cpp
  spec/controller_params_io.cpp
  spec/sim_spec_builder.cpp
)
target_compile_options(swarm_spec PRIVATE ${SWARM_WARNINGS})
# swarm_sim: the arena geometry and SimSpec validation are the simulator's.
target_link_libraries(swarm_spec PUBLIC yaml-cpp swarm_sim)

# --- the trial log: SQLite writer and reader ---------------------------------
# schema.sql is the documented schema; it is compiled in as a string.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/log/schema.sql SWARM_LOG_SCHEMA_SQL)
configure_file(log/schema_sql.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/log/schema_sql.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS log/schema.sql)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/CMakeLists.txt)
  add_subdirectory(analysis)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report/CMakeLists.txt)
  add_subdirectory(report)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/CMakeLists.txt)
  add_subdirectory(dashboard)
endif()

add_library(swarm_log
  log/sqlite_db.cpp
  log/log_writer.cpp
  log/log_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/log/schema_sql.cpp
)
target_compile_options(swarm_log PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_log PUBLIC swarm_spec SQLite::SQLite3 Threads::Threads PRIVATE spdlog::spdlog)

# --- tests ---------------------------------------------------------------------
swarm_add_test(ground_station_test
  SOURCES
    spec/spec_loader_test.cpp
    spec/controller_params_io_test.cpp
    log/log_writer_test.cpp
    log/log_reader_test.cpp
  LIBS swarm_spec swarm_log
  LABELS ground_station
)
if(TARGET ground_station_test)
  target_compile_definitions(ground_station_test PRIVATE SWARM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
endif()
