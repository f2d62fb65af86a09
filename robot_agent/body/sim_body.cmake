# The `sim` body (robot_agent --body sim): a remote body in a sim_agents world
# over DDS. Included from robot_agent/CMakeLists.txt; its test lives in
# sim_agents_test (it needs the world).
set(_sb ${CMAKE_CURRENT_LIST_DIR})
add_library(swarm_sim_body STATIC ${_sb}/sim_body.cpp)
target_compile_options(swarm_sim_body PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_sim_body PUBLIC swarm_controller swarm_dds)
