# sim_agents: the simulated e-puck world (see README.md).
#
# swarm_sim: the pure world + controllers library (no DDS): World,
# Simulation, RunBatch. The experiments sweep and the ground station link it.
add_library(swarm_sim STATIC
  arena.cpp
  batch.cpp
  broad_phase.cpp
  camera_model.cpp
  ir_model.cpp
  odometry_error.cpp
  sim_spec.cpp
  simulation.cpp
  world.cpp
)
target_compile_options(swarm_sim PRIVATE ${SWARM_WARNINGS})
target_include_directories(swarm_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_sim PUBLIC swarm_controller swarm_wire)

set(SIM_AGENTS_TEST_SOURCES
  arena_test.cpp
  camera_model_test.cpp
  ir_model_test.cpp
  odometry_error_test.cpp
  sim_spec_test.cpp
  world_test.cpp
  batch_test.cpp
)
list(FILTER SIM_AGENTS_TEST_SOURCES EXCLUDE REGEX "^$")
set(SIM_AGENTS_TEST_LIBS swarm_sim)

# Only the test files present (the folder is being filled in).
set(_present "")
foreach(_f ${SIM_AGENTS_TEST_SOURCES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_f})
    list(APPEND _present ${_f})
  endif()
endforeach()
if(_present)
  swarm_add_test(sim_agents_test SOURCES ${_present} LIBS ${SIM_AGENTS_TEST_LIBS})
endif()
