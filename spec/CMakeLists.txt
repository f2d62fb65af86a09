# swarm_spec: the trial spec (YAML) loader and its validation, shared by the
# sim_agents executable and the ground station. It sits above the simulator
# (the arena's data is common/geometry.h's, but building its walls and
# validating the SimSpec are the simulator's) and the analysis
# (AnalysisOptionsFor maps a spec to the analysis options).
add_library(swarm_spec STATIC
  yaml_map.cpp
  spec_loader.cpp
  controller_params_io.cpp
  sim_spec_builder.cpp
  analysis_options.cpp
  trial_info.cpp
)
target_compile_options(swarm_spec PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_spec PUBLIC yaml-cpp swarm_common swarm_sim swarm_json swarm_analysis robot_agent_core)

swarm_add_test(spec_test
  SOURCES spec_loader_test.cpp controller_params_io_test.cpp
  LIBS swarm_spec
  LABELS spec)
if(SWARM_BUILD_TESTS)
  target_compile_definitions(spec_test PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
