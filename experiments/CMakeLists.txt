# experiments: sweep specs reproducing the thesis's chapter 4 (see README.md),
# run by `swarm-gs sweep` (ground_station/sweep).

# The committed results are this code's: a few trials of six sweeps at the
# committed seeds must reproduce their rows of experiments/results/*/results.csv.
if(SWARM_BUILD_TESTS)
  add_test(NAME Experiments.CommittedResultsAreThisCodes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/committed_rows_test.sh $<TARGET_FILE:swarm-gs> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Experiments.CommittedResultsAreThisCodes PROPERTIES LABELS experiments TIMEOUT 120)
endif()
