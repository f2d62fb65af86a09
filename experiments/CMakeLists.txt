# experiments: sweep specs reproducing the thesis's chapter 4 (see README.md).
# The sweep machinery (library, `swarm-gs sweep`, swarm-sweep, sweep_test)
# lives in ground_station/sweep and is added here, after ground_station/.
if(TARGET swarm_spec AND TARGET swarm_analysis AND TARGET swarm_report)
  add_subdirectory(${PROJECT_SOURCE_DIR}/ground_station/sweep ${CMAKE_BINARY_DIR}/ground_station/sweep)
endif()
