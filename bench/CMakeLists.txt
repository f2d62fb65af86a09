# Benchmarks: each `./swarm bench NAME` runs bench/NAME.sh, which runs binaries
# built here and prints one key=value line per case. Benchmarks assert nothing.
# Built with the whole project only (not SWARM_ROBOT_ONLY), so every library
# below exists.

# swarm_bench(NAME LIBS...): the executable NAME from NAME.cpp, linked to LIBS.
function(swarm_bench name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

# vicon_bridge: ./swarm bench vicon (bench/vicon.sh)
swarm_bench(vicon_bench swarm_vicon_bridge swarm_dds)
# sim_agents: ./swarm bench sim (bench/sim.sh)
swarm_bench(sim_bench swarm_sim)
# swarm_dds: ./swarm bench dds (bench/dds.sh)
swarm_bench(dds_bench swarm_dds swarm_common)
# robot_agent: ./swarm bench controller (bench/controller.sh)
swarm_bench(controller_bench swarm_controller swarm_dds swarm_common)
# ground_station analysis + report: analysis_bench prints report_s=X (run by bench/recorder.sh)
swarm_bench(analysis_bench swarm_report)
# ground_station recorder: ./swarm bench recorder (bench/recorder.sh)
swarm_bench(recorder_bench swarm_recorder swarm_common)
# robot_agent loop timing: ./swarm bench agent (bench/agent.sh)
swarm_bench(agent_loop_bench robot_agent_core robot_agent_bodies)
