# experiments: sweep specs reproducing the thesis's chapter 4 (see README.md).
# The sweep machinery (library, `swarm-gs sweep`, swarm-sweep, sweep_test)
# lives in ground_station/sweep and is added here, after ground_station/.
if(TARGET swarm_spec AND TARGET swarm_analysis AND TARGET swarm_report)
  add_subdirectory(${PROJECT_SOURCE_DIR}/ground_station/sweep ${CMAKE_BINARY_DIR}/ground_station/sweep)
endif()

# The committed results are this code's: a few trials of six sweeps at the
# committed seeds must reproduce their rows of experiments/results/*/results.csv.
if(SWARM_BUILD_TESTS AND TARGET swarm-gs)
  add_test(NAME Experiments.CommittedResultsAreThisCodes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/committed_rows_test.sh $<TARGET_FILE:swarm-gs> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Experiments.CommittedResultsAreThisCodes PROPERTIES LABELS experiments TIMEOUT 120)
endif()
