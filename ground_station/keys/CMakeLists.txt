# swarm_keys: a lab's DDS Security keys (`swarm-gs keys`), OpenSSL's libcrypto.
find_package(OpenSSL REQUIRED)
add_library(swarm_keys keys.cpp keys_command.cpp)
target_compile_options(swarm_keys PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_keys PUBLIC swarm_dds swarm_subcommand PRIVATE OpenSSL::Crypto CLI11::CLI11)

# The keys, and secured participants on loopback (both vendors and across):
# DDS domains 140-150. Secured trials end to end are in ground_station_test
# (orchestrator/secured_trial_test.cpp).
swarm_add_test(keys_test
  SOURCES keys_test.cpp
  LIBS swarm_keys swarm_dds
  LABELS ground_station dds
)
if(SWARM_BUILD_TESTS)
  # A participant in a process of its own (keys_test_peer.cpp says why).
  add_executable(keys_test_peer keys_test_peer.cpp)
  target_compile_options(keys_test_peer PRIVATE ${SWARM_WARNINGS})
  target_link_libraries(keys_test_peer PRIVATE swarm_dds)
  target_compile_definitions(keys_test PRIVATE SWARM_KEYS_PEER_EXE="$<TARGET_FILE:keys_test_peer>")
  add_dependencies(keys_test keys_test_peer)
endif()
