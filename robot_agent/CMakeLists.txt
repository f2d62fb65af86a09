# robot_agent: see README.md.
#
# swarm_controller: the thesis controller, a pure library (no I/O), linked by
# robot_agent and sim_agents. Depends only on idl/wire_types.h.
add_library(swarm_controller STATIC
  controller/collision_memory.cpp
  controller/controller.cpp
  controller/controller_snapshot.cpp
  controller/event_text.cpp
  controller/odometry.cpp
  controller/params.cpp
  controller/params_table.cpp
  controller/random_walk.cpp
  controller/repel.cpp
)
target_compile_options(swarm_controller PRIVATE ${SWARM_WARNINGS})
target_include_directories(swarm_controller PUBLIC ${PROJECT_SOURCE_DIR})

# robot_agent_bodies: the body registry and the bodies built into robot_agent
# (replay here; the sim and epuck-spi/pipuck libraries are linked in below, and
# each adds one line to body/body_registry.cpp).
add_library(robot_agent_bodies STATIC
  body/body_registry.cpp
  body/check_hardware.cpp
  body/replay_body.cpp
  body/replay_script.cpp
)
target_compile_options(robot_agent_bodies PRIVATE ${SWARM_WARNINGS})
target_link_libraries(robot_agent_bodies PUBLIC swarm_controller yaml-cpp)
include(body/sim_body.cmake)  # `sim`: remote body in a sim_agents world

# robot_agent_core: the agent's logic without DDS (trial handling, telemetry
# and events, the fixed-rate loop, the non-blocking sink, mixed-trial IR).
add_library(robot_agent_core STATIC
  agent/agent_core.cpp
  agent/agent_loop.cpp
  agent/agent_config.cpp
  agent/calibration_file.cpp
  agent/loop_priority.cpp
  agent/queued_sink.cpp
  agent/virtual_ir_mixer.cpp
)
target_compile_options(robot_agent_core PRIVATE ${SWARM_WARNINGS})
target_link_libraries(robot_agent_core PUBLIC swarm_controller Threads::Threads PRIVATE yaml-cpp)

add_executable(robot_agent agent/robot_agent_main.cpp agent/dds_agent_io.cpp)
target_compile_options(robot_agent PRIVATE ${SWARM_WARNINGS})
target_link_libraries(robot_agent PRIVATE robot_agent_core robot_agent_bodies swarm_common swarm_dds
                      swarm_dds_cli CLI11::CLI11 swarm::spdlog)

# One gtest binary for the whole folder. Other folders append their test
# sources to ROBOT_AGENT_TEST_SOURCES (and libraries to ROBOT_AGENT_TEST_LIBS).
set(ROBOT_AGENT_TEST_SOURCES
  controller/collision_memory_test.cpp
  controller/controller_snapshot_test.cpp
  controller/controller_test.cpp
  body/golden_trace_test.cpp
  controller/ir_debouncer_test.cpp
  controller/odometry_test.cpp
  controller/params_test.cpp
  controller/random_walk_test.cpp
  controller/repel_test.cpp
  agent/agent_config_test.cpp
  agent/calibration_file_test.cpp
  agent/agent_core_test.cpp
  agent/agent_loop_test.cpp
  agent/loop_priority_test.cpp
  agent/queued_sink_test.cpp
  agent/virtual_ir_mixer_test.cpp
  body/replay_body_test.cpp
  body/replay_script_test.cpp
)
set(ROBOT_AGENT_TEST_LIBS swarm_controller robot_agent_bodies robot_agent_core)

# The end-to-end tests spawn robot_agent and other processes: not under qemu.
if(NOT CMAKE_CROSSCOMPILING)
  list(APPEND ROBOT_AGENT_TEST_SOURCES
    agent/agent_e2e_test.cpp           # DDS domains 40-59
    agent/agent_mixed_cli_e2e_test.cpp)  # DDS domains 130-134
  # agent_mixed_cli_e2e_test renders frames (swarm_camera) and writes them as
  # PNG (imgcodecs) for the epuck_calibrate_camera tool.
  list(APPEND ROBOT_AGENT_TEST_LIBS swarm_dds swarm_common swarm_camera swarm::opencv_imgcodecs)
endif()
swarm_add_test(robot_agent_test SOURCES ${ROBOT_AGENT_TEST_SOURCES} LIBS ${ROBOT_AGENT_TEST_LIBS}
               LABELS robot_agent)
if(SWARM_BUILD_TESTS)
  target_compile_definitions(robot_agent_test PRIVATE
    ROBOT_AGENT_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/controller/testdata")
  if(NOT CMAKE_CROSSCOMPILING)
    target_compile_definitions(robot_agent_test PRIVATE ROBOT_AGENT_EXE="$<TARGET_FILE:robot_agent>"
      EPUCK_CALIBRATE_CAMERA_EXE="$<TARGET_FILE:epuck_calibrate_camera>")
    add_dependencies(robot_agent_test robot_agent epuck_calibrate_camera)
  endif()
endif()

# e-puck hardware: camera library + calibrate-camera, and the
# `epuck-spi` body library with its own test binary (epuck_body_test).
add_subdirectory(camera)
include(body/epuck_spi.cmake)
# The bodies in robot_agent's registry (body/body_registry.cpp) besides replay.
target_link_libraries(robot_agent_bodies PUBLIC swarm_sim_body swarm_epuck_body)
