# ground_station/sweep: parameter sweeps of batch-mode trials (experiments/),
# `swarm-gs sweep` (linked into swarm-gs by ground_station/CMakeLists.txt).
add_library(swarm_sweep STATIC
  sweep_spec.cpp
  sweep_trial.cpp
  results_csv.cpp
  summary.cpp
  sweep_runner.cpp
  sweep_outputs.cpp
  sweep_command.cpp
  shard.cpp
  sweep_merge.cpp
  sweep_status.cpp
  sweep_slurm.cpp
  single_trials.cpp
  single_trials_report.cpp
)
target_compile_options(swarm_sweep PRIVATE ${SWARM_WARNINGS})
target_include_directories(swarm_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarm_sweep
  PUBLIC swarm_spec swarm_analysis swarm_sim swarm_subcommand yaml-cpp
  PRIVATE swarm_report swarm_build_version swarm_common swarm::opencv CLI11::CLI11 Threads::Threads)

# swarm-sweep: the same subcommand as a stand-alone executable.
add_executable(swarm-sweep sweep_main.cpp)
target_compile_options(swarm-sweep PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm-sweep PRIVATE swarm_sweep swarm_common CLI11::CLI11)

swarm_add_test(sweep_test
  SOURCES
    sweep_spec_test.cpp
    results_csv_test.cpp
    summary_test.cpp
    sweep_runner_test.cpp
    sweep_command_test.cpp
    shard_test.cpp
    sweep_merge_test.cpp
    single_trials_test.cpp
  LIBS swarm_sweep CLI11::CLI11
  LABELS ground_station
)
if(SWARM_BUILD_TESTS)
  target_compile_definitions(sweep_test PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# A real single-node Slurm in a temporary directory (slurm_sweep_test.sh):
# 3 shards + merge submitted by `swarm-gs sweep submit --slurm`, merged ==
# unsharded. Skipped (exit 77) when not root or slurm-wlm is missing.
if(SWARM_BUILD_TESTS)
  add_test(NAME SlurmSweep.ShardsAndMergeOnARealCluster
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:swarm-gs>)
  set_tests_properties(SlurmSweep.ShardsAndMergeOnARealCluster PROPERTIES
    LABELS "slurm;ground_station" TIMEOUT 240 SKIP_RETURN_CODE 77)
endif()
